#!/bin/sh
# Self-test of the function-size rule of the static-analysis gate (readability-function-size): with a profile of
# the project (the root .clang-tidy for firmware and HAL, limit 60; sim_host/.clang-tidy for the simulator, limit
# 80), a function whose body runs LIMIT + 1 lines below its opening brace must fail clang-tidy naming the check, and
# one of LIMIT lines must pass. Exit 77 (skipped) when clang-tidy is not installed.
# Usage: function_size_selftest.sh SOURCE_DIR [PROFILE_DIR LIMIT]   (default: . 60)
set -eu
root=$1
profile=${2:-.}
limit=${3:-60}
TIDY=${CLANG_TIDY:-clang-tidy}
command -v "$TIDY" > /dev/null 2>&1 || { echo "function-size self-test: $TIDY not found, skipped"; exit 77; }
work=$(mktemp -d "${TMPDIR:-/tmp}/bcu_fsize.XXXXXX")
trap 'rm -rf "$work"' EXIT
cp "$root/$profile/.clang-tidy" "$work/.clang-tidy"
# plant N: a function whose body runs N lines below its opening brace (the last one holds the closing brace).
plant() {
  {
    echo "int planted(int x);"
    echo "int planted(int x) {"
    i=1
    while [ "$i" -lt "$1" ]; do echo "    x = x + $i;"; i=$((i + 1)); done
    echo "    return x; }"
  } > "$work/planted_$1.cpp"
}
fails=0
for n in "$limit" $((limit + 1)); do
  plant "$n"
  rc=0
  out=$("$TIDY" --quiet "$work/planted_$n.cpp" -- -std=c++17 2>&1) || rc=$?
  if [ "$n" -eq "$limit" ]; then
    if [ $rc -eq 0 ]; then echo "function-size self-test: ok   $n-line function passes"; else
      echo "function-size self-test: FAIL $n-line function rejected: $out"; fails=$((fails + 1)); fi
  elif [ $rc -ne 0 ] && echo "$out" | grep -q "readability-function-size"; then
    echo "function-size self-test: ok   $n-line function fails the gate (readability-function-size)"
  else
    echo "function-size self-test: FAIL $n-line function passed: $out"; fails=$((fails + 1))
  fi
done
[ $fails -eq 0 ]
