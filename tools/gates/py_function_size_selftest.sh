#!/bin/sh
# Self-test of tools/gates/py_function_size.py: on a planted tools/ tree a function of LIMIT lines passes and one
# of LIMIT + 1 fails, named with file, line and length. Exit 77 (skipped) without python3.
# Usage: py_function_size_selftest.sh SOURCE_DIR [LIMIT]   (default 80)
set -eu
gate=$1/tools/gates/py_function_size.py
limit=${2:-80}
command -v python3 > /dev/null 2>&1 || { echo "py function-size self-test: python3 not found, skipped"; exit 77; }
work=$(mktemp -d "${TMPDIR:-/tmp}/bcu_pysize.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/tools"
plant() {   # plant N: a function of N lines, def line included
  {
    echo "def planted(x):"
    i=2
    while [ "$i" -lt "$1" ]; do echo "    x = x + $i"; i=$((i + 1)); done
    echo "    return x"
  } > "$work/tools/planted.py"
}
fails=0
plant "$limit"
if out=$(python3 "$gate" "$work" "$limit" 2>&1); then echo "py function-size self-test: ok   $limit-line function passes"; else
  echo "py function-size self-test: FAIL $limit-line function rejected: $out"; fails=$((fails + 1)); fi
plant $((limit + 1))
rc=0
out=$(python3 "$gate" "$work" "$limit" 2>&1) || rc=$?
if [ $rc -eq 1 ] && echo "$out" | grep -q "tools/planted.py:1: planted() is $((limit + 1)) lines"; then
  echo "py function-size self-test: ok   $((limit + 1))-line function fails the gate (file, line, length named)"
else
  echo "py function-size self-test: FAIL $((limit + 1))-line function (rc $rc): $out"; fails=$((fails + 1))
fi
[ $fails -eq 0 ]
