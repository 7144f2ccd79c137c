#!/bin/sh
# Tests mirror the modules: every firmware module firmware/<folder>/<module>.cpp has its unit test
# tests/<folder>/test_<module>.cpp. Prints each module without one and exits 1 when there is one.
# Usage: test_mirror.sh SOURCE_DIR
set -eu
cd "$1"
missing=0
n=0
for src in firmware/*/*.cpp; do
  folder=$(basename "$(dirname "$src")")
  module=$(basename "$src" .cpp)
  n=$((n + 1))
  if [ ! -f "tests/$folder/test_$module.cpp" ]; then
    echo "test-mirror gate: $src has no tests/$folder/test_$module.cpp"
    missing=$((missing + 1))
  fi
done
[ "$missing" -eq 0 ] || exit 1
echo "test-mirror gate: all $n firmware modules have tests/<folder>/test_<module>.cpp"
