#!/bin/sh
# Gate: firmware/ includes only the non-allocating standard headers of the allow-list below, and never names the
# heap, exceptions or RTTI. Exit 1 naming file and line of the first violation.
set -eu
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
allowed='^(cstdint|cstddef|cstring|limits|type_traits)$'
status=0
for f in $(find "$root/firmware" -name '*.cpp' -o -name '*.hpp' | sort); do
  grep -n '#include <' "$f" | while IFS= read -r line; do
    hdr=$(echo "$line" | sed 's/.*#include <\([^>]*\)>.*/\1/')
    if ! echo "$hdr" | grep -Eq "$allowed"; then
      echo "$f:${line%%:*}: standard header <$hdr> is not on the firmware allow-list"; exit 1
    fi
  done || status=1
  if grep -nE '\b(new|delete|malloc|free|throw|try|catch|typeid|dynamic_cast)\b[^_]' "$f" | grep -vE '^\s*[0-9]+:\s*//' | grep -vE '//.*\b(new|delete|free|throw|try|catch)\b' >/dev/null; then
    grep -nE '\b(new|delete|malloc|free|throw|try|catch|typeid|dynamic_cast)\b[^_]' "$f" | grep -vE '//' | head -1 | sed "s|^|$f:|;s|$| (heap, exception or RTTI keyword)|"
    status=1
  fi
done
[ $status -eq 0 ] && echo "firmware headers and keywords: clean"
exit $status
