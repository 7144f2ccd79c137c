#!/bin/sh
# bcu_campaign's folders never hold a figure they cannot back:
#  (1) a write that fails, at every write (spec.ini, run.ini, the journal, runs.csv, worst/, campaign.json, each
#      figure; test hook BCU_TEST_WRITE_FAULT): exit 1, no campaign.json or runs.csv of a former campaign left,
#      the journal kept for --resume (which then gives the clean bytes), failed figures said in campaign.json;
#  (2) a reused folder keeps no former figure (--no-plots) and no former worst/ file;
#  (3) the statistics are of the finished runs, and campaign.json and the console say how many failed;
#  (4) --merge refuses a corrupt shard row (each class of damage) with file:line, the value and what was
#      expected, exit 2, nothing written; and an output folder that is one of its inputs;
#  (5) runs.csv and campaign.json are valid UTF-8 CSV and JSON whatever bytes a sampled text holds.
# Usage: campaign_outputs_check.sh BCU_CAMPAIGN SOURCE_DIR WORK_DIR
set -eu
camp=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); src=$2; work=$3
spec="$src/sim_host/campaigns/envelope.ini"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3   # the interpreter bcu_campaign starts
plots=no; if "$py" -c "import matplotlib" 2>/dev/null; then plots=yes; fi
figures="cdf_efficiency.png cdf_distance_ratio.png ratio_vs_v0.png"
run() { "$camp" "$spec" --runs 6 --seed 11 --jobs 2 "$@"; }
run --out "$work/clean" --no-plots > /dev/null
outputs_gone() {   # DIR: nothing of a finished campaign is left in DIR
  for f in runs.csv campaign.json worst/worst.csv worst/000.ini $figures; do
    [ ! -e "$1/$f" ] || fail "$1/$f is left after a failed write"
  done
}

# (1) every write fails once
for name in spec.ini run.ini runs.partial.csv runs.csv worst.csv 000.ini campaign.json $( [ $plots = yes ] && echo $figures ); do
  d="$work/fault_$name"
  run --out "$d" --no-plots > /dev/null
  for f in $figures; do printf 'former' > "$d/$f"; done   # a former campaign's figures
  set +e
  case $name in   # the figures are made only where their own write is the one that fails (they are slow)
    *.png) BCU_TEST_WRITE_FAULT=$name run --out "$d" > "$d.stdout" 2> "$d.stderr"; rc=$?;;
    *) BCU_TEST_WRITE_FAULT=$name run --out "$d" --no-plots > "$d.stdout" 2> "$d.stderr"; rc=$?;;
  esac
  set -e
  [ $rc -eq 1 ] || { cat "$d.stderr"; fail "$name write failed: exit $rc, expected 1"; }
  ! find "$d" -name '*.tmp' | grep -q . || fail "$name write failed: a .tmp file is left"
  case $name in
    *.png)
      python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert 'plots not written' in d['error'], d['error']" \
        "$d/campaign.json" || fail "$name write failed: campaign.json does not say so"
      for f in $figures; do [ ! -e "$d/$f" ] || fail "$name write failed, yet $f is there"; done;;
    spec.ini|run.ini|runs.partial.csv)
      outputs_gone "$d";;
    *)
      outputs_gone "$d"
      [ -f "$d/runs.partial.csv" ] || fail "$name write failed and the journal is gone"
      grep -q -- "--resume writes the outputs again" "$d.stderr" || fail "$name: no word of --resume"
      run --out "$d" --resume --no-plots > /dev/null
      for f in runs.csv campaign.json worst/worst.csv; do cmp "$d/$f" "$work/clean/$f" || fail "$name: resume gives other $f"; done;;
  esac
  echo "ok   write of $name fails: exit 1, no former figure left"
done
for k in 0 1 2; do run --shard $k/3 --out "$work/s$k" > /dev/null; done
set +e
BCU_TEST_WRITE_FAULT=campaign.json "$camp" --merge "$work/mf" "$work/s0" "$work/s1" "$work/s2" --no-plots > /dev/null 2>&1; rc=$?
set -e
[ $rc -eq 1 ] || fail "merge with a failed campaign.json write: exit $rc"
outputs_gone "$work/mf"
echo "ok   merge: a failed write leaves no runs.csv or campaign.json"

# (2) a reused folder: former figures and worst/ files do not stay
d="$work/reused"
"$camp" "$spec" --runs 25 --seed 11 --jobs 2 --out "$d" --no-plots > /dev/null
for f in $figures; do printf 'former' > "$d/$f"; done
run --out "$d" --no-plots > /dev/null
for f in $figures; do [ ! -e "$d/$f" ] || fail "--no-plots keeps the former $f"; done
[ "$(ls "$d/worst" | grep -c '\.ini$')" -eq 6 ] || { ls "$d/worst"; fail "worst/ keeps the former campaign's files"; }
echo "ok   reused folder: no former figure or worst/ file"

# (3) statistics of the finished runs
printf '[campaign]\nname = short\nruns = 12\nseed = 3\n[maneuver]\nv_end_mps = 10\nmax_time_s = 13\n[aircraft]\nmass_kg = 64500\n[sample]\nmaneuver.v0_mps = uniform 55 75\n' > "$work/short.ini"
"$camp" "$work/short.ini" --out "$work/short" --no-plots > "$work/short.stdout"
python3 - "$work/short" "$work/short.stdout" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
stats = json.load(open(sys.argv[1] + "/campaign.json"))
done = sorted(float(r["distance_ratio"]) for r in rows if r["rc"] == "0")
failed = len(rows) - len(done)
assert 0 < failed < len(rows), f"want some failed runs, got {failed} of {len(rows)}"
assert stats["failed"] == failed and stats["finished"] == len(done), stats
pos = 0.5 * (len(done) - 1)
lo = int(pos)
median = done[lo] + (done[min(lo + 1, len(done) - 1)] - done[lo]) * (pos - lo)
assert abs(stats["distance_ratio"]["median"] - median) < 1e-12, (stats["distance_ratio"], median)
out = open(sys.argv[2]).read()
assert f"{failed} failed; figures over the {len(done)} finished" in out, out
print(f"ok   statistics over the {len(done)} finished runs, {failed} failed said")
PY

# (4) corrupt shard rows: one class of damage each, in shard s1 (rows of runs 1 and 4 on lines 2 and 3)
for s in 0 1 2; do rm -f "$work/s$s"/*.png; done
shard_sums() { find "$work/s0" "$work/s1" "$work/s2" -type f | sort | xargs cat | md5sum; }
sums=$(shard_sums)
expect_merge_refused() {   # CASE TEXT: the merge of s0, bad/ (s1 damaged), s2 exits 2 with TEXT, writes nothing
  set +e
  "$camp" --merge "$work/m_$1" "$work/s0" "$work/bad" "$work/s2" --no-plots > /dev/null 2> "$work/$1.stderr"; rc=$?
  set -e
  [ $rc -eq 2 ] || { cat "$work/$1.stderr"; fail "corrupt shard ($1): exit $rc, expected 2"; }
  grep -qF -- "$2" "$work/$1.stderr" || { cat "$work/$1.stderr"; fail "corrupt shard ($1): message lacks '$2'"; }
  [ ! -e "$work/m_$1" ] || fail "corrupt shard ($1): the merge wrote its folder"
  echo "ok   corrupt shard, $1: refused"
}
damage() {   # CASE COLUMN VALUE: bad/ = s1 with COLUMN of run 4 set to VALUE (python, by header name)
  rm -rf "$work/bad"; cp -r "$work/s1" "$work/bad"
  python3 - "$work/bad/runs.csv" "$2" "$3" <<'PY'
import sys
path, col, value = sys.argv[1:]
lines = open(path, newline="").read().split("\n")
head = lines[0].split(",")
f = lines[2].split(",")
f[head.index(col)] = value
lines[2] = ",".join(f)
open(path, "w", newline="").write("\n".join(lines))
PY
}
r="bad/runs.csv:3: run 4: "
damage trailing_text efficiency_pct 97.5abc;  expect_merge_refused trailing_text "${r}efficiency_pct = '97.5abc': expected a decimal in [0, 100]"
damage nan efficiency_pct nan;                expect_merge_refused nan "${r}efficiency_pct = 'nan': expected a decimal in [0, 100]"
damage negative distance_ratio -5;            expect_merge_refused negative "${r}distance_ratio = '-5': expected a decimal >= 0"
damage hex longest_lock_s 0x1p-3;             expect_merge_refused hex "${r}longest_lock_s = '0x1p-3': expected a decimal >= 0"
damage empty stopping_distance_m "";          expect_merge_refused empty "${r}stopping_distance_m = '': expected a decimal >= 0"
damage rc rc 7;                               expect_merge_refused rc "${r}rc = '7': expected 0 (ok), 1 (failed)"
damage reached reached_v_end 2;               expect_merge_refused reached "${r}reached_v_end = '2': expected 0 or 1"
damage class runway_class tarmac;             expect_merge_refused class "${r}runway_class = 'tarmac': expected dry | wet"
damage share ndi_share 1.5;                   expect_merge_refused share "${r}ndi_share = '1.5': expected a decimal in [0, 1]"
damage sampled sample.maneuver.v0_mps 99;     expect_merge_refused sampled "${r}sample.maneuver.v0_mps = '99': expected '"
damage index index 3;                         expect_merge_refused index "bad/runs.csv:3: run 3: index = '3': expected a run of shard 1/3"
ncol=$(head -n 1 "$work/s1/runs.csv" | tr ',' '\n' | wc -l)   # 53; 54 in the fixed-point build (saturations)
damage columns lock_after_step_s "-1,0";      expect_merge_refused columns "bad/runs.csv:3: expected $ncol fields starting with a run index, got $((ncol + 1))"
damage landing_column first_torque_s nan;     expect_merge_refused landing_column "${r}first_torque_s = 'nan': expected nothing (a ground start), a braking mode, or a finite decimal"
rm -rf "$work/bad"; cp -r "$work/s1" "$work/bad"
python3 -c "import sys; t=open(sys.argv[1]).read(); open(sys.argv[1],'w').write(t[:t.rstrip('\n').rindex('-') + 1])" "$work/bad/runs.csv"
expect_merge_refused cut "bad/runs.csv:3: expected a newline at the end of the last row (a cut file?)"
[ "$(shard_sums)" = "$sums" ] || fail "a refused merge changed a shard"
# The output folder is an input (by any spelling of its path): refused, the shard untouched.
s0sum=$(cat "$work/s0/runs.csv" "$work/s0/campaign.json" | md5sum)
set +e
"$camp" --merge "$work/./s0" "$work/s0" "$work/s1" "$work/s2" --no-plots > /dev/null 2> "$work/self.stderr"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "is the input folder" "$work/self.stderr" || { cat "$work/self.stderr"; fail "merge into an input: exit $rc"; }
[ "$(cat "$work/s0/runs.csv" "$work/s0/campaign.json" | md5sum)" = "$s0sum" ] || fail "merge into an input changed it"
echo "ok   merge into one of its inputs: refused"

# (5) runs.csv and campaign.json are UTF-8 (and CSV and JSON) whatever bytes a sampled text holds
printf '[campaign]\nname = utf\nruns = 2\n[maneuver]\nv0_mps = 60\nv_end_mps = 10\n[sample]\nscenario.description = choice caf\351,\377"x" ok\n' > "$work/utf.ini"
"$camp" "$work/utf.ini" --out "$work/utf" --no-plots > /dev/null
python3 - "$work/utf" <<'PY' || fail "runs.csv or campaign.json of a sampled text with invalid bytes is not UTF-8 CSV / JSON"
import csv, io, json, sys
text = open(sys.argv[1] + "/runs.csv", "rb").read().decode("utf-8")
rows = list(csv.reader(io.StringIO(text)))
assert all(len(r) == len(rows[0]) for r in rows), rows
assert {r[rows[0].index("sample.scenario.description")] for r in rows[1:]} <= {"caf\ufffd;\ufffd'x'", "ok"}, rows
json.loads(open(sys.argv[1] + "/campaign.json", "rb").read().decode("utf-8"))
PY
echo "ok   runs.csv and campaign.json are UTF-8 with invalid sampled bytes as U+FFFD"
echo "campaign outputs check: all passed"
