#!/bin/sh
# Gate: firmware/ includes only the non-allocating standard headers of the allow-list below, and its code (comments
# stripped) never names the heap, exceptions or RTTI. Exit 1 naming file and line of every violation.
set -eu
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
allowed='^(cstdint|cstddef|cstring|limits|type_traits)$'
keywords='\b(new|delete|malloc|calloc|realloc|free|throw|try|catch|typeid|dynamic_cast)\b'
status=0
for f in $(find "$root/firmware" -name '*.cpp' -o -name '*.hpp' | sort); do
  bad=$(sed -n 's/^[[:space:]]*#include <\([^>]*\)>.*/\1/p' "$f" | grep -Ev "$allowed" || true)
  for hdr in $bad; do
    echo "$f: standard header <$hdr> is not on the firmware allow-list"
    status=1
  done
  if sed 's://.*$::' "$f" | grep -nE "$keywords" | sed "s|^|$f:|;s|$| (heap, exception or RTTI keyword)|" | grep .; then
    status=1
  fi
done
[ $status -eq 0 ] && echo "firmware headers and keywords: clean"
exit $status
