#!/bin/sh
# File-size gate: no source, script or test file of firmware/, hal/, sim_host/, tools/ and tests/ over LIMIT lines
# (default 400). A file that long holds more than one topic: split it by topic, as the modules are split. Prints
# every file over the limit with its length, and exits 1 when there is one.
# Usage: file_size.sh SOURCE_DIR [LIMIT]
set -eu
root=$1
limit=${2:-400}
cd "$root"
over=$(find firmware hal sim_host tools tests -type f \
         \( -name '*.cpp' -o -name '*.hpp' -o -name '*.c' -o -name '*.h' -o -name '*.py' -o -name '*.sh' \) \
         -exec wc -l {} + | awk -v limit="$limit" '$2 != "total" && $1 > limit { print "  " $2 ": " $1 " lines" }')
n=$(find firmware hal sim_host tools tests -type f \
      \( -name '*.cpp' -o -name '*.hpp' -o -name '*.c' -o -name '*.h' -o -name '*.py' -o -name '*.sh' \) | wc -l)
if [ -n "$over" ]; then
  echo "file-size gate: FAIL, files over $limit lines:"
  echo "$over"
  exit 1
fi
echo "file-size gate: $n files, none over $limit lines"
