#!/bin/sh
# Cortex-M3 PIL smoke run of the fixed-point build (tools/test.sh): the dry RTO on QEMU mps2-an385 must give a
# command trace bit-identical to the host-fixed run, and the report gives the M3 tick against the AN385 budget
# (tools/timing_budget_an385.txt). Exit 1 on a trace difference or a failed run; the tick budget is reported,
# not enforced (firmware/common/FIXED_POINT.md: the M3 tick target is not met yet). Exit 77 without QEMU.
# Usage: tools/m3_pil_smoke.sh [OUT_DIR]   (needs build/host-fixed and build/cortex-m3)
set -eu
cd "$(dirname "$0")/.."
out=${1:-build/host-fixed/m3_pil_smoke}
sim=build/host-fixed/sim_host/bcu_sim
image=build/cortex-m3/hal/cortex_m/bcu_pil_an385.elf
command -v "${BCU_QEMU:-qemu-system-arm}" >/dev/null || { echo "m3_pil_smoke: qemu-system-arm not found: skipped"; exit 77; }
for f in "$sim" "$image"; do
  [ -e "$f" ] || { echo "m3_pil_smoke: $f missing: cmake --preset host-fixed/cortex-m3 and build"; exit 2; }
done
rm -rf "$out"
"$sim" sim_host/scenarios/rto_dry.ini --out "$out/host" --no-plots >/dev/null
BCU_PIL_IMAGE="$PWD/$image" "$sim" sim_host/scenarios/rto_dry.ini --pil --out "$out/m3" --no-plots >/dev/null
if ! cmp -s "$out/host/trace.csv" "$out/m3/trace.csv"; then
  echo "m3_pil_smoke: FAIL: the M3 PIL trace differs from the host-fixed run ($out/host, $out/m3)"
  exit 1
fi
echo "m3_pil_smoke: rto_dry on mps2-an385: trace.csv bit-identical to host-fixed ($(wc -l < "$out/m3/trace.csv") rows)"
sed -n 's/^  instructions per tick: /m3_pil_smoke: M3 instructions per tick: /p; s/^  at 25 MHz/m3_pil_smoke: at 25 MHz/p' \
  "$out/m3/timing_report.txt"
