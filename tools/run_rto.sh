#!/bin/sh
# Quick start, command 1: installs what is missing, configures and builds the host preset, runs a scenario
# (default: the dry-runway RTO) and prints its summary. Outputs land in runs/<scenario name>/.
# Usage: tools/run_rto.sh [SCENARIO.ini] [bcu_sim options...]
set -eu
cd "$(dirname "$0")/.."
sh tools/deps.sh
SCEN="${1:-sim_host/scenarios/rto_dry.ini}"
[ $# -gt 0 ] && shift
cmake --preset host >/dev/null
cmake --build --preset host --target bcu_sim >/dev/null
exec ./build/host/sim_host/bcu_sim "$SCEN" "$@"
