#!/bin/sh
# bcu_sim as a user runs it: (1) a bad scenario file exits 2 with file:line and writes nothing; (2) the same
# scenario run twice gives the same bytes out (summary.json, trace.csv).
# Usage: cli_check.sh BCU_SIM SOURCE_DIR WORK_DIR
set -eu
sim=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
printf '[scenario]\nname = bad\n[maneuver]\nv0_mps = fast\nv_end_mps = 10\n' > "$work/bad.ini"
set +e
"$sim" "$work/bad.ini" --out "$work/bad_out" --no-plots > "$work/bad.stdout" 2> "$work/bad.stderr"
rc=$?
set -e
[ $rc -eq 2 ] || { echo "bad scenario: exit $rc, expected 2"; exit 1; }
grep -q "bad.ini:4: expected a number for maneuver.v0_mps" "$work/bad.stderr" || { cat "$work/bad.stderr"; exit 1; }
[ ! -e "$work/bad_out" ] || { echo "bad scenario wrote $work/bad_out"; exit 1; }
"$sim" "$src/sim_host/scenarios/rto_dry.ini" --out "$work/a" --no-plots > /dev/null
"$sim" "$src/sim_host/scenarios/rto_dry.ini" --out "$work/b" --no-plots > /dev/null
cmp "$work/a/summary.json" "$work/b/summary.json"
cmp "$work/a/trace.csv" "$work/b/trace.csv"
ls "$work/a" | grep -q '\.tmp$' && { echo "temporary file left behind"; exit 1; }
echo "cli: bad input rejected (exit 2, nothing written); two runs byte-identical"
