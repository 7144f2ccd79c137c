#!/bin/sh
# Split-friction landings, fault-free (sim_host/campaigns/landing_split.ini, 500 landings, seed 1): every landing
# reaches v_end and none locks a wheel for more than 0.1 s. Light bouncing touchdowns locked their slippery-side wheels
# for 17-29 s in 14 of them while the under-reading rule took wheels that had never spun up for failed sensors.
# (Run 330's runway exit is open: firmware/supervisor/LANDING.md.)
# Usage: landing_split_check.sh BCU_CAMPAIGN SOURCE_DIR WORK_DIR
set -eu
camp=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
"$camp" "$src/sim_host/campaigns/landing_split.ini" --jobs 2 --no-plots --out "$work/out" > "$work/console.txt"
py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" - "$work/out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1] + "/campaign.json"))
print("landing split: %d finished, %d not at v_end, %d locks > 0.1 s" % (d["finished"], d["not_reached_v_end"], d["locks_over_0_1s"]))
if d["finished"] != 500 or d["not_reached_v_end"] != 0 or d["locks_over_0_1s"] != 0:
    print("FAIL: expected 500 finished at v_end and no lock over 0.1 s"); sys.exit(1)
PY
