#!/bin/sh
# Directional control over the split-friction fault campaign (sim_host/campaigns/faults_split.ini, 500 RTOs, seed 1;
# CS 25.735(b)): every run reaches v_end, none leaves the runway or strays more than 3 m from the centreline, and no
# wheel locks for more than 0.1 s. With the yaw limit standing aside for metered wheels 108 runs strayed over 3 m,
# 7 left the runway (up to 80 m) and 13 locked a wheel.
# Usage: split_faults_check.sh BCU_CAMPAIGN SOURCE_DIR WORK_DIR
set -eu
camp=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
"$camp" "$src/sim_host/campaigns/faults_split.ini" --jobs 2 --no-plots --out "$work/out" > "$work/console.txt"
py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" - "$work/out" <<'PY'
import csv, json, sys
d = json.load(open(sys.argv[1] + "/campaign.json"))
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
lat = max(float(r["max_lateral_m"]) for r in rows)
exits = [r["index"] for r in rows if float(r["runway_exit_s"]) >= 0.0]
bad = []
if d["finished"] != 500 or d["not_reached_v_end"] != 0: bad.append("finished %s, not at v_end %s" % (d["finished"], d["not_reached_v_end"]))
if lat > 3.0: bad.append("max lateral deviation %.2f m, expected <= 3" % lat)
if exits: bad.append("runway exits in runs " + " ".join(exits))
if d["locks_over_0_1s"] != 0: bad.append("%d runs with a lock > 0.1 s, expected 0" % d["locks_over_0_1s"])
print("split faults: 500 runs, max lateral %.2f m, %d exits, %d locks > 0.1 s" % (lat, len(exits), d["locks_over_0_1s"]))
if bad:
    print("FAIL: " + "; ".join(bad)); sys.exit(1)
PY
