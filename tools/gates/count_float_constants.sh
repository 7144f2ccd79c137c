#!/bin/sh
# Gate: plain floating literals in firmware .cpp files. A tuning value is an entry of the parameter table
# (firmware/config/param_table.hpp); a fixed bound is a named constant of firmware/config/limits.hpp, with its
# unit in the name and a comment that says why. What is left in the .cpp files are the literals of the
# allow-list and a few mathematical coefficients (a Pade approximant's 12, a regression's sum of squares).
# Allow-list, by value (0.0f, 0.f, 0e0f are the same literal):
#   0 and 1 : the neutral elements, a clamp to a share or a slip in [0, 1], 1 - x;
#   0.5     : halves (a mean of two, the trapezoid, the first Pade coefficient);
#   2       : doubles in the equations themselves (eq. 11's 2 zeta omega_0, a second difference).
# Comments are not code: // to the end of the line is dropped before counting. Lists every other literal with file
# and line, and fails when there are more than LIMIT.
# Usage: count_float_constants.sh SOURCE_DIR [LIMIT]   (default limit 15)
set -eu
root=$1
limit=${2:-15}
[ -d "$root/firmware" ] || { echo "count_float_constants: $root has no firmware/ folder"; exit 2; }
found=$(cd "$root" && find firmware -name '*.cpp' | sort | xargs awk '
  {
    line = $0
    sub(/\/\/.*$/, "", line)
    while (match(line, /(^|[^A-Za-z0-9_.])([0-9]+\.[0-9]*|\.[0-9]+|[0-9]+[eE][-+]?[0-9]+)([eE][-+]?[0-9]+)?[fFlL]?/)) {
      lit = substr(line, RSTART, RLENGTH)
      sub(/^[^0-9.]/, "", lit)
      line = substr(line, RSTART + RLENGTH)
      if (lit !~ /[.eE]/) continue
      v = lit; sub(/[fFlL]$/, "", v); v = v + 0
      if (v == 0 || v == 1 || v == 0.5 || v == 2) continue
      printf "%s:%d: %s\n", FILENAME, FNR, lit
    }
  }' || true)
n=$(printf '%s' "$found" | grep -c . || true)
printf '%s\n' "$found" | grep . | sed 's/^/  /' || true
if [ "$n" -gt "$limit" ]; then
  echo "firmware float literals: FAIL, $n outside the allow-list {0, 1, 0.5, 2} in firmware .cpp files (limit $limit): name them in config/limits.hpp or the parameter table"
  exit 1
fi
echo "firmware float literals: $n outside the allow-list {0, 1, 0.5, 2} in firmware .cpp files (limit $limit)"
