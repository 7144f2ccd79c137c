#!/bin/sh
# bcu_campaign as a user runs it, on the shipped envelope spec (a few runs):
#  (1) a bad spec exits 2 with file:line and writes nothing;
#  (2) --jobs 1 and --jobs 2 give the same bytes (runs.csv, campaign.json, worst/);
#  (3) three shards merged give the unsharded bytes; a merge with a shard missing is refused;
#  (4) a campaign stopped by SIGTERM keeps its finished rows and --resume completes it to the same bytes;
#  (5) bcu_sim replays worst/000.ini to the figures of its runs.csv row;
#  (6) a run that fails (v_end not reached) is recorded with its error and the campaign goes on;
#  (8) --out --no-plots, --runs, --shard and --jobs beyond their caps, sampler keys beyond their generator's range:
#      exit 2 with the value and the limit, nothing written.
# Usage: campaign_cli_check.sh BCU_CAMPAIGN BCU_SIM SOURCE_DIR WORK_DIR
set -eu
camp=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); sim=$2; src=$3; work=$4
spec="$src/sim_host/campaigns/envelope.ini"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
same() { for f in runs.csv campaign.json worst/worst.csv worst/000.ini; do cmp "$1/$f" "$2/$f" || fail "$1/$f differs from $2/$f"; done; }

# (1) bad spec: error on the right line, exit 2, no output folder
printf '[campaign]\nname = bad\nruns = 4\n[maneuver]\nv_end_mps = 10\n[sample]\nmaneuver.v0_mps = uniform 50 500\n' > "$work/bad.ini"
set +e
"$camp" "$work/bad.ini" --out "$work/bad_out" > "$work/bad.stdout" 2> "$work/bad.stderr"; rc=$?
set -e
[ $rc -eq 2 ] || fail "bad spec: exit $rc, expected 2"
grep -q "bad.ini:7: with maneuver.v0_mps = 500: expected maneuver.v0_mps in \[1, 120\]" "$work/bad.stderr" || { cat "$work/bad.stderr"; fail "bad spec message"; }
[ ! -e "$work/bad_out" ] || fail "bad spec wrote $work/bad_out"

# (2) jobs
n=9
"$camp" "$spec" --runs $n --seed 11 --jobs 1 --out "$work/j1" --no-plots > /dev/null
"$camp" "$spec" --runs $n --seed 11 --jobs 2 --out "$work/j2" --no-plots > /dev/null
same "$work/j1" "$work/j2"
[ "$(wc -l < "$work/j1/runs.csv")" -eq $((n + 1)) ] || fail "runs.csv does not hold $n rows"

# (3) shards and merge
for k in 0 1 2; do "$camp" "$spec" --runs $n --seed 11 --shard $k/3 --out "$work/s$k" --no-plots > /dev/null; done
set +e
"$camp" --merge "$work/m_missing" "$work/s0" "$work/s2" > /dev/null 2> "$work/missing.stderr"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "do not hold run 1" "$work/missing.stderr" || fail "merge with a missing shard: exit $rc"
[ ! -e "$work/m_missing" ] || fail "refused merge wrote its folder"
"$camp" --merge "$work/m" "$work/s2" "$work/s0" "$work/s1" --no-plots > /dev/null
same "$work/j1" "$work/m"

# (4) interrupt and resume
"$camp" "$spec" --runs $n --seed 11 --jobs 1 --out "$work/r" --no-plots > /dev/null 2> "$work/r.stderr" &
pid=$!
deadline=$(( $(date +%s) + 60 ))
while [ "$(cat "$work/r/runs.partial.csv" 2>/dev/null | wc -l)" -lt 4 ]; do
    [ "$(date +%s)" -lt $deadline ] || { kill -KILL $pid; fail "no rows in the journal after 60 s"; }
    kill -0 $pid 2>/dev/null || fail "campaign ended before it could be interrupted"
    sleep 0.05
done
kill -TERM $pid
set +e
wait $pid; rc=$?
set -e
[ $rc -eq 130 ] || fail "interrupted campaign: exit $rc, expected 130"
kept=$(($(wc -l < "$work/r/runs.partial.csv") - 1))
[ $kept -ge 3 ] && [ $kept -lt $n ] || fail "journal keeps $kept rows"
[ ! -e "$work/r/runs.csv" ] || fail "interrupted campaign wrote runs.csv"
set +e
"$camp" "$spec" --runs $n --seed 11 --out "$work/r" --no-plots > /dev/null 2>&1; rc=$?
set -e
[ $rc -eq 2 ] || fail "a second start without --resume: exit $rc, expected 2"
"$camp" "$spec" --runs $n --seed 11 --jobs 2 --out "$work/r" --resume --no-plots > "$work/r.stdout"
grep -q "$((n - kept)) runs in" "$work/r.stdout" || { cat "$work/r.stdout"; fail "resume did not run just the $((n - kept)) missing runs"; }
same "$work/j1" "$work/r"

# (5) replay of the worst run
"$sim" "$work/j1/worst/000.ini" --out "$work/replay" --no-plots > /dev/null
python3 - "$work/j1" "$work/replay/summary.json" <<'PY'
import csv, json, sys
folder, summary = sys.argv[1], json.load(open(sys.argv[2]))
index = int(next(csv.DictReader(open(folder + "/worst/worst.csv")))["index"])
row = next(r for r in csv.DictReader(open(folder + "/runs.csv")) if int(r["index"]) == index)
# summary.json holds 10 significant digits: the runs.csv value printed the same way must read the same.
for col, key in [("stopping_distance_m", "stopping_distance_m"), ("min_distance_m", "min_distance_m"),
                 ("efficiency_pct", "efficiency_pct"), ("longest_lock_s", "max_lock_s"),
                 ("distance_ratio", "distance_ratio")]:
    a, b = float("%.10g" % float(row[col])), float("%.10g" % float(summary[key]))
    if a != b:
        sys.exit(f"replay of run {index}: {col} {row[col]} != {summary[key]}")
print(f"replay: run {index} (worst/000.ini) gives its runs.csv figures")
PY

# (6) a failing run is data
printf '[campaign]\nname = short\nruns = 3\n[maneuver]\nv_end_mps = 10\nmax_time_s = 2\n[sample]\nmaneuver.v0_mps = uniform 50 60\n' > "$work/short.ini"
"$camp" "$work/short.ini" --out "$work/short" --no-plots > /dev/null
python3 - "$work/short" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
stats = json.load(open(sys.argv[1] + "/campaign.json"))
assert len(rows) == 3 and all(r["rc"] == "1" and "v_end" in r["error"] for r in rows), rows
assert stats["failed"] == 3 and stats["not_reached_v_end"] == 3, stats
PY
# (7) the locks counted as a friction step's are the rows whose lock began within 0.5 s of one
python3 - "$work/j1" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
stats = json.load(open(sys.argv[1] + "/campaign.json"))
at_step = sum(1 for r in rows if float(r["longest_lock_s"]) > 0.1 and 0.0 <= float(r["lock_after_step_s"]) <= 0.5)
assert stats["locks_over_0_1s_at_friction_step"] == at_step <= stats["locks_over_0_1s"], stats
assert all(float(r["lock_after_step_s"]) == -1.0 for r in rows if float(r["longest_lock_s"]) == 0.0)
PY
# (8) command line and spec gaps: exit 2, the value and the limit, nothing written
refused() {   # TEXT ARGS...
  text=$1; shift
  set +e
  "$camp" "$@" > /dev/null 2> "$work/refused.stderr"; rc=$?
  set -e
  [ $rc -eq 2 ] && grep -qF -- "$text" "$work/refused.stderr" || { cat "$work/refused.stderr"; fail "$*: exit $rc, want 2 and '$text'"; }
  echo "ok   refused: $*"
}
cd "$work"   # a refused --out --no-plots must not make ./--no-plots here
refused "--out needs a folder, got '--no-plots'" "$spec" --out --no-plots
[ ! -e "$work/--no-plots" ] || fail "a folder named --no-plots was made"
refused "--runs needs an integer in [1, 100000000], got '200000000'" "$spec" --runs 200000000 --out "$work/x"
refused "--shard needs K/N with 0 <= K < N <= 100000, got '0/2000000000'" "$spec" --shard 0/2000000000 --out "$work/x"
refused "--jobs needs an integer in [1, 256], got '1000'" "$spec" --jobs 1000 --out "$work/x"
refused "--merge needs a folder, got '-x'" --merge -x "$work/j1"
printf '[campaign]\nname = g\nruns = 4\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n[sample]\nrunway.condition = choice dry ice\nrunway.segments = int 1 100\n' > "$work/seg.ini"
refused "seg.ini:9: expected runway.segments to be an integer in [1, 16], got '100'" "$work/seg.ini" --out "$work/x"
printf '[campaign]\nname = g\nruns = 4\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n[sample]\nrunway.condition = choice dry ice\nrunway.segments = int 1 3\nrunway.start_m = uniform -100 1500\n' > "$work/start.ini"
refused "start.ini:10: expected runway.start_m to be a number >= 0" "$work/start.ini" --out "$work/x"
[ ! -e "$work/x" ] || fail "a refused command wrote $work/x"
echo "campaign cli: bad spec rejected; jobs, shards+merge and resume byte-identical; worst run replays; failed runs recorded; locks at a friction step counted; flags and sampler keys beyond their range refused"
