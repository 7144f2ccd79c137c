#!/bin/sh
# Self-test of tools/gates/count_float_constants.sh on a planted tree: the allow-list (0, 1, 0.5, 2 in any
# spelling) and literals in comments are not counted; three other literals (a suffixed one, an exponent without a
# point, a double) are, each named with file and line; the gate passes at a limit of 3 and fails at 2. And on the
# source tree itself it fails with a limit one below its count.
# Usage: float_constants_selftest.sh SOURCE_DIR
set -eu
gate=$1/tools/gates/count_float_constants.sh
work=$(mktemp -d "${TMPDIR:-/tmp}/bcu_floats.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/firmware/x"
cat > "$work/firmware/x/planted.cpp" <<'SRC'
float a(float x) { return (0.0f * x) + 1.f + (0.5f * x) + (2.0f * x) + 0.f; }   // 3.5f in a comment
float b(float x) { return x * 0.1f; }
float c(float x) { return x * 1e-4f; }
double d(double x) { return x * 100.0; }
int e(int x) { return x * 10; }
SRC
fails=0
check() {   # check LIMIT EXPECTED_RC WHAT
  rc=0
  out=$(sh "$gate" "$work" "$1" 2>&1) || rc=$?
  if [ $rc -eq "$2" ]; then echo "float-literal self-test: ok   $3"; else
    echo "float-literal self-test: FAIL $3 (rc $rc): $out"; fails=$((fails + 1)); fi
}
check 3 0 "3 planted literals pass at limit 3"
check 2 1 "3 planted literals fail at limit 2"
out=$(sh "$gate" "$work" 3)
for want in "planted.cpp:2: 0.1f" "planted.cpp:3: 1e-4f" "planted.cpp:4: 100.0"; do
  if echo "$out" | grep -q "$want"; then echo "float-literal self-test: ok   $want named"; else
    echo "float-literal self-test: FAIL $want not named: $out"; fails=$((fails + 1)); fi
done
if echo "$out" | grep -qE "planted.cpp:1:|: 10$"; then
  echo "float-literal self-test: FAIL an allow-listed literal, a comment or an integer counted: $out"; fails=$((fails + 1))
fi
n=$(sh "$gate" "$1" 1000 | sed -n 's/^firmware float literals: \([0-9]*\) outside.*/\1/p')
if [ -n "$n" ] && [ "$n" -gt 0 ] && ! sh "$gate" "$1" $((n - 1)) > /dev/null 2>&1; then
  echo "float-literal self-test: ok   the source tree's $n fail at limit $((n - 1))"
else
  echo "float-literal self-test: FAIL the source tree's count ($n) passed below itself"; fails=$((fails + 1))
fi
[ $fails -eq 0 ]
