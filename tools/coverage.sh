#!/bin/sh
# Branch coverage of firmware/ by the host tests (preset host-coverage, --coverage), reported by gcovr.
# Usage: tools/coverage.sh [MIN_BRANCH_PERCENT]   Writes build/host-coverage/coverage/{summary.txt,index.html}.
# Needs: gcovr (Debian package gcovr). Fails when branch coverage is below MIN_BRANCH_PERCENT (default 0: report).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
min=${1:-0}
build=build/host-coverage
cmake --preset host-coverage >/dev/null
# shellcheck disable=SC2086
cmake --build --preset host-coverage ${BCU_COVERAGE_TARGETS:+--target $BCU_COVERAGE_TARGETS}
find "$build" -name '*.gcda' -delete
ctest --test-dir "$build" --output-on-failure -LE pil ${BCU_COVERAGE_TESTS:+-R "$BCU_COVERAGE_TESTS"}
mkdir -p "$build/coverage"
gcovr --root "$root" --filter "$root/firmware/" --object-directory "$build" \
  --exclude-unreachable-branches --exclude-throw-branches \
  --branches --txt "$build/coverage/summary.txt" --html-details "$build/coverage/index.html" \
  --print-summary --fail-under-branch "$min"
cat "$build/coverage/summary.txt"
