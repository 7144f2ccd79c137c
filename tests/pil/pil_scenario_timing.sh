#!/bin/sh
# Tick-timing budget on a whole scenario in PIL (ctest pil_timing_<scenario>): runs bcu_sim SCENARIO --pil with the
# instruction-count plugin, checks the worst tick against tools/timing_budget.txt with tools/timing_report.py
# (exit 1 over budget), then proves the check bites: the same CSV against a budget 1 cycle below the worst tick
# must fail. Exit 77 (skip) without qemu-system-arm or the cortex-m4f PIL image.
# Usage: pil_scenario_timing.sh BCU_SIM SCENARIO.ini OUT_DIR PIL_IMAGE SOURCE_DIR [PYTHON]
set -eu
sim=$1 scenario=$2 out=$3 image=$4 src=$5 py=${6:-python3}
command -v "${BCU_QEMU:-qemu-system-arm}" >/dev/null || { echo "skip: qemu-system-arm not found"; exit 77; }
[ -r "${BCU_PIL_IMAGE:-$image}" ] || { echo "skip: PIL image not built: $image"; exit 77; }
rm -rf "$out"
"$sim" "$scenario" --pil --out "$out" --no-plots --no-trace
[ -s "$out/tick_timing.csv" ] || { echo "FAIL: no $out/tick_timing.csv"; exit 1; }
# The report's own exit status decides (through a pipe into tee it would be lost).
rc=0
"$py" "$src/tools/timing_report.py" "$out/tick_timing.csv" --budget "$src/tools/timing_budget.txt" \
  --json "$out/tick_timing.json" > "$out/timing_check.txt" || rc=$?
cat "$out/timing_check.txt"
[ "$rc" -eq 0 ] || { echo "FAIL: $scenario over the tick budget (timing_report.py exit $rc)"; exit 1; }
# Budget self-test: a budget just below the measured worst tick must fail the check.
worst=$(sed -n 's/.*"worst_tick_cycles": \([0-9]*\).*/\1/p' "$out/tick_timing.json")
"$py" - "$src/tools/timing_budget.txt" "$worst" > "$out/tight_budget.txt" <<'PY'
import sys
vals = {}
for line in open(sys.argv[1], encoding="utf-8"):
    line = line.split("#", 1)[0].strip()
    if "=" in line:
        k, v = (s.strip() for s in line.split("=", 1))
        vals[k] = float(v)
tick_cycles = vals["tick_period_us"] * 1e-6 * vals["core_clock_hz"]
vals["budget_fraction"] = (float(sys.argv[2]) - 1.0) / tick_cycles
for k, v in vals.items():
    print(f"{k} = {v!r}")
PY
if "$py" "$src/tools/timing_report.py" "$out/tick_timing.csv" --budget "$out/tight_budget.txt" > "$out/tight_check.txt"; then
  echo "FAIL: timing_report.py passed a budget below the worst tick ($worst cycles)"; exit 1
fi
grep -q "^FAIL: worst tick" "$out/tight_check.txt" || { echo "FAIL: no FAIL line"; cat "$out/tight_check.txt"; exit 1; }
echo "budget check bites: a budget of $((worst - 1)) cycles fails"
