#!/bin/sh
# Static-analysis gate: clang-tidy (.clang-tidy, every check an error) and cppcheck on the firmware and the
# firmware-grade HAL sources, and clang-tidy with sim_host/.clang-tidy and tools/.clang-tidy (function size) on the
# simulator and the tools; zero findings required. Needs a configured host build for compile_commands.json.
# Usage: tools/gates/static_analysis.sh [BUILD_DIR]   (default build/host)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/host}
[ -f "$build/compile_commands.json" ] || { echo "no $build/compile_commands.json: cmake --preset host first"; exit 2; }
TIDY=${CLANG_TIDY:-clang-tidy}
files=$(cd "$root" && ls firmware/*/*.cpp hal/host/*.cpp hal/link/*.cpp | sed "s|^|$root/|")
status=0
echo "clang-tidy: $(echo "$files" | wc -l) files"
# shellcheck disable=SC2086
"$TIDY" -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option $files >"$build/clang-tidy.log" 2>&1 || status=1
grep -E "(warning|error):" "$build/clang-tidy.log" | grep -v "warnings generated" || true
[ $status -eq 0 ] && echo "clang-tidy: 0 findings" || echo "clang-tidy: FAIL (see $build/clang-tidy.log)"

# The simulator and the tools with their own profiles (sim_host/.clang-tidy, tools/.clang-tidy: the function-size
# limit), eight files at a time on two cores.
for area in sim_host tools; do
  area_files=$(cd "$root" && find "$area" -name '*.cpp' -o -name '*.c' | sort | sed "s|^|$root/|")
  echo "clang-tidy ($area profile): $(echo "$area_files" | wc -l) files"
  area_status=0
  echo "$area_files" | xargs -P 2 -n 8 "$TIDY" -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option \
    >"$build/clang-tidy-$area.log" 2>&1 || area_status=1
  grep -E "(warning|error):" "$build/clang-tidy-$area.log" | grep -v "warnings generated" || true
  if [ $area_status -eq 0 ]; then echo "clang-tidy ($area profile): 0 findings"; else
    echo "clang-tidy ($area profile): FAIL (see $build/clang-tidy-$area.log)"; status=1; fi
done

# Target-only sources (startup, MMIO) are checked by cppcheck with the target's defines.
echo "cppcheck: firmware/ hal/"
if ! cppcheck --quiet --error-exitcode=1 --std=c++17 --language=c++ --enable=warning,style,performance,portability \
    --inline-suppr --suppress=missingIncludeSystem --suppress=unusedFunction --suppress=unmatchedSuppression --suppress=useStlAlgorithm \
    -I "$root/firmware" -I "$root/hal/include" -I "$root/hal" -I "$root/hal/host" \
    -I "$root/hal/cortex_m/common" -I "$root/hal/cortex_m/mps2_an386" \
    "$root/firmware" "$root/hal/host" "$root/hal/link" "$root/hal/cortex_m/common" 2>"$build/cppcheck.log"; then
  status=1
fi
if [ -s "$build/cppcheck.log" ]; then
  cat "$build/cppcheck.log"
  status=1
else
  echo "cppcheck: 0 findings"
fi
exit $status
