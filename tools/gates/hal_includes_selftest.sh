#!/bin/sh
# Self-test of tools/gates/hal_includes.sh: on a planted tree it must fail on a HAL source that includes a firmware
# internal (core/, config/, app/), naming the file and line, and pass on one that includes firmware/common/ only.
# Usage: hal_includes_selftest.sh SOURCE_DIR
set -eu
gate=$1/tools/gates/hal_includes.sh
work=$(mktemp -d "${TMPDIR:-/tmp}/bcu_hal_inc.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/firmware/common" "$work/firmware/core" "$work/firmware/config" "$work/firmware/app" "$work/hal/link"
printf '#include <cstdint>\n#include "common/bcu_io.hpp"\n#include "hal/bcu_hal.hpp"\n' > "$work/hal/link/clean.hpp"
fails=0
if out=$(sh "$gate" "$work" 2>&1); then echo "hal-includes self-test: ok   common/ include passes"; else
  echo "hal-includes self-test: FAIL clean tree rejected: $out"; fails=$((fails + 1)); fi
for bad in core/bcu_core.hpp config/param_table.hpp app/bcu_app.hpp; do
  printf '// planted\n#include "%s"\n' "$bad" > "$work/hal/link/planted.cpp"
  rc=0
  out=$(sh "$gate" "$work" 2>&1) || rc=$?
  if [ $rc -eq 1 ] && echo "$out" | grep -q "hal/link/planted.cpp:2:#include \"$bad\""; then
    echo "hal-includes self-test: ok   $bad fails the gate (file and line named)"
  else
    echo "hal-includes self-test: FAIL $bad passed (rc $rc): $out"; fails=$((fails + 1))
  fi
done
[ $fails -eq 0 ]
