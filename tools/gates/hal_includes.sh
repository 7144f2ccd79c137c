#!/bin/sh
# Gate: hal/ includes no firmware internal. The HAL sits below the application layer (firmware/app includes
# hal/bcu_hal.hpp), so the only firmware headers it may name are those of firmware/common/, the shared layer
# below every firmware folder (the plain I/O records, the scalar type, the application's entry points:
# core/DESIGN.md, "Layers"). Any other "<folder>/..." include, where <folder> is a folder of firmware/, is a loop
# between the two trees: named with file and line, exit 1.
# Usage: hal_includes.sh SOURCE_DIR
set -eu
root=$1
[ -d "$root/hal" ] && [ -d "$root/firmware" ] || { echo "hal_includes: $root has no hal/ or firmware/ folder"; exit 2; }
folders=$(cd "$root/firmware" && find . -mindepth 1 -maxdepth 1 -type d ! -name common | sed 's|^\./||' | sort)
pattern=$(printf '%s\n' $folders | paste -sd '|' -)
status=0
n=0
for f in $(cd "$root" && find hal -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c' \) | sort); do
  n=$((n + 1))
  [ -n "$pattern" ] || continue
  if grep -nE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"<]($pattern)/" "$root/$f" | sed "s|^|$f:|;s|$|  (a firmware internal: hal/ may include firmware/common/ only)|" | grep .; then
    status=1
  fi
done
if [ $status -eq 0 ]; then
  echo "hal includes: $n files, no firmware header outside firmware/common/"
else
  echo "hal includes: FAIL"
fi
exit $status
