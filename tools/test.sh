#!/bin/sh
# Quick start, command 2 (and what CI runs): installs what is missing, then
#  1. cross-builds the firmware for Cortex-M4F and Cortex-M7 with -Werror and runs the image gates (no heap, no
#     exceptions, no double precision, flash/RAM/stack budgets) and the real-time smoke runs in QEMU; the same for
#     the fixed-point build on the FPU-less Cortex-M3 (mps2-an385), whose gate also forbids every soft-float routine;
#  2. builds the host preset and runs the whole test suite (firmware, plant, scenarios, faults, PIL bit identity
#     and timing budget against the M4F image);
#  3. builds the fixed-point host preset (host-fixed) and runs its suite (the float-only pins excluded, see
#     firmware/common/FIXED_POINT.md; the M3 PIL bit identity included), then the M3 PIL smoke run;
#  4. runs the static-analysis gate (clang-tidy MISRA-flavoured profile, cppcheck): zero findings.
set -eu
cd "$(dirname "$0")/.."
sh tools/deps.sh qemu-system-arm clang-tidy cppcheck slurm-wlm munge parallel valgrind
for preset in cortex-m4f cortex-m7 cortex-m3; do
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --test-dir "build/$preset" --output-on-failure
done
cmake --preset host >/dev/null
cmake --build --preset host
ctest --preset host
cmake --preset host-fixed >/dev/null
cmake --build --preset host-fixed
ctest --preset host-fixed
sh tools/m3_pil_smoke.sh
sh tools/gates/static_analysis.sh build/host
echo "test.sh: all host and target tests passed, gates clean"
