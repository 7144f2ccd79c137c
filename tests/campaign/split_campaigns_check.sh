#!/bin/sh
# The split-friction campaigns' claims (CS 25.735(b): no single failure may lose braking or directional control):
# - faults_split.ini (500 RTOs, one random single fault each, pilot on the centreline): every run reaches v_end, none
#   leaves the runway or strays more than 3 m from the centreline, none locks a wheel > 0.1 s. With the yaw limit
#   standing aside for metered wheels 108 runs strayed over 3 m, 7 left the runway (up to 80 m) and 13 locked.
# - landing_split.ini (500 fault-free landings): every landing reaches v_end and none locks > 0.1 s. Light bouncing
#   touchdowns locked their slippery-side wheels for 17-29 s in 14 of them while the under-reading rule took wheels
#   that had never spun up for failed sensors. (Its run 330's runway exit is open: firmware/supervisor/LANDING.md.)
# Usage: split_campaigns_check.sh BCU_CAMPAIGN SOURCE_DIR WORK_DIR
set -eu
camp=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
for spec in faults_split landing_split; do
    "$camp" "$src/sim_host/campaigns/$spec.ini" --jobs 2 --no-plots --out "$work/$spec" > "$work/$spec.txt"
done
py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" - "$work" <<'PY'
import csv, json, sys
bad = []
for spec, lateral in (("faults_split", True), ("landing_split", False)):
    d = json.load(open("%s/%s/campaign.json" % (sys.argv[1], spec)))
    rows = list(csv.DictReader(open("%s/%s/runs.csv" % (sys.argv[1], spec))))
    lat = max(float(r["max_lateral_m"]) for r in rows)
    exits = [r["index"] for r in rows if float(r["runway_exit_s"]) >= 0.0]
    print("%s: %d finished, %d not at v_end, %d locks > 0.1 s, max lateral %.2f m, exits %s"
          % (spec, d["finished"], d["not_reached_v_end"], d["locks_over_0_1s"], lat, " ".join(exits) or "none"))
    if d["finished"] != 500 or d["not_reached_v_end"] != 0 or d["locks_over_0_1s"] != 0:
        bad.append(spec + ": expected 500 finished at v_end and no lock over 0.1 s")
    if lateral and (lat > 3.0 or exits):
        bad.append(spec + ": expected every run within 3 m of the centreline and on the runway")
if bad:
    print("FAIL: " + "; ".join(bad)); sys.exit(1)
PY
