#!/bin/sh
# CI entry for the targets: cross builds of both boards, image gates, QEMU smoke runs, PIL tests
# (bit identity, link faults, timing budget) and static analysis. Run from a clean clone after the host build
# dependencies are installed. Debian packages: gcc-arm-none-eabi libnewlib-arm-none-eabi
# libstdc++-arm-none-eabi-newlib qemu-system-arm clang-tidy cppcheck gcovr python3 (plus the host build's).
set -eu
cd "$(dirname "$0")/../.."
for preset in cortex-m4f cortex-m7; do
  cmake --preset "$preset"
  cmake --build --preset "$preset"
  ctest --test-dir "build/$preset" --output-on-failure
done
cmake --preset host
cmake --build --preset host
ctest --test-dir build/host --output-on-failure -L "pil|link"
sh tools/gates/static_analysis.sh build/host
