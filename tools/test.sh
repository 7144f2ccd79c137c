#!/bin/sh
# Quick start, command 2 (and what CI runs): installs what is missing, builds the host preset and runs the whole
# test suite, then cross-builds the firmware for the Cortex-M4F target with -Werror.
set -eu
cd "$(dirname "$0")/.."
sh tools/deps.sh
cmake --preset host
cmake --build --preset host
ctest --preset host
cmake --preset cortex-m4f
cmake --build --preset cortex-m4f
echo "test.sh: all host tests passed; cortex-m4f firmware built without warnings"
