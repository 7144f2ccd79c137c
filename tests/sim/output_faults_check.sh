#!/bin/sh
# bcu_sim's outputs never claim more than was written:
#  (1) a write that fails, at every write of a run (trace.csv, summary.json, each figure, PIL tick_timing.csv; the test hook
#      BCU_TEST_WRITE_FAULT, and a real full file with ulimit -f): exit 1, summary.json says in "error" what was
#      not written (or, when summary.json itself failed, nothing of the run is left), no .tmp, no partial set of
#      figures;
#  (2) a reused folder keeps nothing of the former run (trace.csv, figures) that this run did not write;
#  (3) summary.json is valid UTF-8 JSON whatever bytes the description holds.
# Usage: output_faults_check.sh BCU_SIM SOURCE_DIR WORK_DIR
set -eu
sim=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
dry="$src/sim_host/scenarios/rto_dry.ini"
ice="$src/sim_host/scenarios/rto_single_wheel_ice.ini"
fail() { echo "FAIL: $*"; exit 1; }
py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3   # the interpreter bcu_sim starts
plots=no; if "$py" -c "import matplotlib" 2>/dev/null; then plots=yes; fi
figures="speeds.png slip.png aircraft_speed.png grip_moment.png"

# summary_says DIR TEXT: summary.json is strict UTF-8 JSON whose "error" holds TEXT.
summary_says() {
  python3 - "$1/summary.json" "$2" <<'PY' || fail "$1/summary.json: no error naming '$2'"
import json, sys
d = json.loads(open(sys.argv[1], "rb").read().decode("utf-8"))
assert d["error"] and sys.argv[2] in d["error"], d["error"]
PY
}
no_tmp() { ! ls "$1" | grep -q '\.tmp$' || { ls "$1"; fail "$1: a .tmp file is left"; }; }

# A folder that holds a whole former run, every output of it (figures too when they can be made).
former_run() {
  rm -rf "$1"
  if [ $plots = yes ]; then "$sim" "$dry" --out "$1" > /dev/null; else "$sim" "$dry" --out "$1" --no-plots > /dev/null; fi
}

# (1) every write fails once
for name in trace.csv summary.json $( [ $plots = yes ] && echo $figures ); do
  d="$work/fault_$name"
  former_run "$d"
  set +e
  if [ $plots = yes ]; then
    BCU_TEST_WRITE_FAULT=$name "$sim" "$dry" --out "$d" > "$d.stdout" 2> "$d.stderr"; rc=$?
  else
    BCU_TEST_WRITE_FAULT=$name "$sim" "$dry" --out "$d" --no-plots > "$d.stdout" 2> "$d.stderr"; rc=$?
  fi
  set -e
  [ $rc -eq 1 ] || { cat "$d.stderr"; fail "$name write failed: exit $rc, expected 1"; }
  no_tmp "$d"
  [ ! -e "$d/$name" ] || fail "$name write failed, yet $d/$name is there"
  case $name in
    summary.json)
      left=$(ls "$d")
      [ -z "$left" ] || fail "summary.json write failed, yet the run left: $left"
      grep -q "summary.json not written" "$d.stderr" || fail "no message for the failed summary.json";;
    trace.csv)
      summary_says "$d" "trace.csv not written"
      for f in $figures; do [ ! -e "$d/$f" ] || fail "trace.csv write failed, yet $f (the former run's) is there"; done;;
    *)
      summary_says "$d" "plots not written"
      for f in $figures; do [ ! -e "$d/$f" ] || fail "$name write failed, yet $f is there (a part of a set)"; done
      [ -f "$d/trace.csv" ] || fail "$name write failed and took trace.csv with it";;
  esac
  echo "ok   write of $name fails: exit 1, the folder says so"
done
# PIL: tick_timing.csv (when the Cortex-M4F image and QEMU are there; else said and skipped).
d="$work/fault_tick_timing"
former_run "$d"
set +e
BCU_TEST_WRITE_FAULT=tick_timing.csv "$sim" "$dry" --pil --no-plots --out "$d" > "$d.stdout" 2> "$d.stderr"; rc=$?
set -e
if [ $rc -eq 2 ] && grep -q "not found" "$d.stderr"; then
  echo "skip write of tick_timing.csv: $(head -1 "$d.stderr")"
else
  [ $rc -eq 1 ] || { cat "$d.stderr"; fail "tick_timing.csv write failed: exit $rc, expected 1"; }
  summary_says "$d" "tick_timing.csv not written"
  [ ! -e "$d/tick_timing.csv" ] && [ ! -e "$d/timing_report.txt" ] || fail "tick_timing.csv write failed, yet timing files are there"
  echo "ok   write of tick_timing.csv fails: exit 1, the folder says so"
fi
# A real full file: the trace outgrows ulimit -f, SIGXFSZ ignored so write() fails with EFBIG.
d="$work/ulimit"
former_run "$d"
set +e
(ulimit -f 200; trap '' XFSZ; exec "$sim" "$dry" --out "$d" --no-plots) > "$d.stdout" 2> "$d.stderr"; rc=$?
set -e
[ $rc -eq 1 ] || { cat "$d.stderr"; fail "trace over ulimit -f: exit $rc, expected 1"; }
summary_says "$d" "trace.csv not written"
[ ! -e "$d/trace.csv" ] || fail "trace over ulimit -f: a trace.csv is left"
no_tmp "$d"
echo "ok   trace.csv over ulimit -f: exit 1, summary.json error set, no trace.csv"

# (2) a reused folder: the ice run without trace or figures leaves nothing of the dry run beside its summary
d="$work/reused"
former_run "$d"
"$sim" "$ice" --out "$d" --no-trace --no-plots > /dev/null
[ "$(ls "$d")" = "summary.json" ] || { ls "$d"; fail "reused folder keeps the former run's files"; }
grep -q '"scenario": "rto_single_wheel_ice"' "$d/summary.json" || fail "reused folder: summary.json is not the ice run's"
former_run "$d"
"$sim" "$ice" --out "$d" --no-plots > /dev/null
[ "$(ls "$d" | tr '\n' ' ')" = "summary.json trace.csv " ] || { ls "$d"; fail "reused folder with --no-plots keeps figures"; }
echo "ok   reused folder: only this run's files"

# (3) UTF-8: raw Latin-1 and invalid bytes in the description
printf '[scenario]\nname = utf\ndescription = caf\351\377\376 "quoted" back\\slash\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n' > "$work/utf.ini"
"$sim" "$work/utf.ini" --out "$work/utf" --no-plots --no-trace > /dev/null
python3 - "$work/utf/summary.json" <<'PY' || fail "summary.json of a description with invalid bytes is not UTF-8 JSON"
import json, sys
d = json.loads(open(sys.argv[1], "rb").read().decode("utf-8"))
assert d["description"] == 'caf\ufffd\ufffd\ufffd "quoted" back\\slash', d["description"]
PY
echo "ok   summary.json is UTF-8 JSON with invalid description bytes as U+FFFD"
echo "output faults check: all passed"
