#!/bin/sh
# Command-line contract of bcu_tune's parameter overrides: --list prints one row per table entry; an unknown name,
# a value that is not a number (or not a whole number for a count), a value outside its range and a set that
# breaks a cross-field rule each exit 2 with a message naming the parameter (or the rule), before any scenario runs;
# so do a value outside the plain decimal grammar (hex, a blank, inf), a name given twice, and no scenario.
# Usage: bcu_tune_check.sh BCU_TUNE SOURCE_DIR
set -u
tune=$1
src=$2
sc="$src/sim_host/scenarios/rto_single_wheel_dry.ini"
fails=0
expect() {   # expect EXIT TEXT ARGS...
  want_rc=$1 want=$2
  shift 2
  out=$("$tune" "$@" 2>&1)
  rc=$?
  if [ "$rc" -eq "$want_rc" ] && echo "$out" | grep -qF -- "$want"; then
    echo "ok   bcu_tune $*: exit $rc, '$want'"
  else
    echo "FAIL bcu_tune $*: exit $rc (want $want_rc), output: $out"
    fails=$((fails + 1))
  fi
}
rows=$("$tune" --list | wc -l)
if [ "$rows" -gt 80 ]; then echo "ok   bcu_tune --list: $rows lines"; else echo "FAIL bcu_tune --list: $rows lines"; fails=$((fails + 1)); fi
expect 0 "autobrake_decel_kp" --list
expect 2 "unknown parameter 'no_such_param'" no_such_param=1 "$sc"
expect 2 "spindown_slip = 'abc': expected a decimal number in [0.3, 1]" spindown_slip=abc "$sc"
expect 2 "chain_test_ticks = '1.5': expected a whole number in [0, 10]" chain_test_ticks=1.5 "$sc"
# Strict numbers (the scenario files' grammar): no hex float, no hex count, no blank, no inf; each name once.
expect 2 "tick_s = '0x1p-7': expected a decimal number" tick_s=0x1p-7 "$sc"
expect 2 "braked_wheels = '0x4': expected a whole number" braked_wheels=0x4 "$sc"
expect 2 "spindown_slip = ' 0.8': expected a decimal number" "spindown_slip= 0.8" "$sc"
expect 2 "spindown_slip = 'inf': expected a decimal number" spindown_slip=inf "$sc"
expect 2 "spindown_slip given twice (spindown_slip=0.9); expected each name once" spindown_slip=0.8 spindown_slip=0.9 "$sc"
expect 2 "law_select given twice (law_select=1)" law=slip law_select=1 "$sc"
# No scenario, no argument at all, an unknown option: the usage, exit 2.
expect 2 "usage: bcu_tune" 
expect 2 "no scenario given" spindown_slip=0.8
expect 2 "unknown option --bogus" --bogus "$sc"
expect 0 "usage: bcu_tune" --help
expect 2 "spindown_slip = 2 is outside [0.3, 1]" spindown_slip=2 "$sc"
expect 2 "cross-field rule of params_cross_valid(): spinup_slip < spindown_slip" spinup_slip=0.6 spindown_slip=0.5 "$sc"
expect 0 "eff" spindown_slip=0.8 "$sc"
[ $fails -eq 0 ] || { echo "bcu_tune check: $fails failed"; exit 1; }
echo "bcu_tune check: all passed"
