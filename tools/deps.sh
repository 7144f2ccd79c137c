#!/bin/sh
# Installs the Debian packages the build needs, only those missing. Sourced by run_rto.sh and test.sh.
# Usage: tools/deps.sh [extra packages...]
set -eu
PKGS="cmake g++ make libgtest-dev libbenchmark-dev libeigen3-dev python3 python3-matplotlib \
gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib $*"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "deps: installing:$missing"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -q >/dev/null
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends $missing >/dev/null
fi
