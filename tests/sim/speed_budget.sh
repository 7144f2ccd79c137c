#!/bin/sh
# Simulator speed budget by instruction count (valgrind callgrind: the same count on a loaded or an idle machine,
# unlike wall time, which CI never judges): bcu_sim on the dry aircraft RTO, with and without its trace.csv, must
# stay within the budgets below. The figures are printed for the record.
# Usage: speed_budget.sh BCU_SIM SOURCE_DIR     exit 77 (CTest: skipped) when valgrind is not installed
set -eu
sim=$1
src=$2
# Budgets in instructions, all threads: whole process 73.7 M and 62.2 M without the trace with the streamed trace
# (84.6 M and 62.2 M at 22af5d9, 140.8 M and 118.6 M at 4d31db3, before the four-wheel sub-steps); about 15 % of
# room for other changes.
budget_trace=85000000
budget_no_trace=75000000
if ! command -v valgrind >/dev/null 2>&1; then
  echo "SKIPPED: valgrind not installed (apt-get install valgrind)"
  exit 77
fi
if ! grep -qw avx2 /proc/cpuinfo || ! grep -qw fma /proc/cpuinfo; then
  echo "SKIPPED: CPU without AVX2 and FMA: the wheels take the scalar sub-steps, which these budgets do not cover"
  exit 77
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/bcu_speed_budget.XXXXXX")
trap 'rm -rf "$work"' EXIT
status=0
# check NAME BUDGET ARGS...: runs bcu_sim under callgrind and compares its instruction count with BUDGET.
check() {
  name=$1; budget=$2; shift 2
  valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$sim" "$src/sim_host/scenarios/rto_dry.ini" \
    --no-plots --out "$work/$name" "$@" > /dev/null 2> "$work/$name.log"
  count=$(sed -n 's/.*I *refs: *//p' "$work/$name.log" | tr -d ',' | tail -n 1)
  if [ -z "$count" ]; then
    echo "FAIL: $name: no instruction count from valgrind (see below)"
    cat "$work/$name.log"
    status=1
    return
  fi
  if [ "$count" -le "$budget" ]; then
    echo "speed budget: $name: $count instructions (budget $budget)"
  else
    echo "FAIL: speed budget: $name: $count instructions, over the budget of $budget"
    status=1
  fi
}
check rto_dry_with_trace "$budget_trace"
check rto_dry_no_trace "$budget_no_trace" --no-trace
exit $status
