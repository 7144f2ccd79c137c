#!/bin/sh
# M3 evidence for the fixed-point type: PROBE (a translation unit using every operation of common/fixed_q.hpp)
# and firmware/common/fixed_q.cpp are built with the CPU flags of tools/cmake/arm-none-eabi-m3.cmake (Cortex-M3,
# soft-float ABI), -O3 -ffunction-sections and STRICT_FLAGS (the firmware's warning set, -Werror), linked with
# libgcc and its entry as the root, and the objects and the image must reference no __aeabi_f*/__aeabi_d* or
# other libgcc soft-float routine. Exit 0 clean, 1 a float routine (named), 2 bad use or build failure,
# 77 no arm-none-eabi-g++ (skipped).
# With --plant in place of PROBE, a probe with one float addition is checked and the gate must fail naming
# __aeabi_fadd (exit 0 when it does).
# Usage: fixed_q_m3_check.sh SOURCE_DIR PROBE|--plant OUT_DIR "STRICT_FLAGS"
set -eu
[ $# -eq 4 ] || { echo "usage: $0 SOURCE_DIR PROBE|--plant OUT_DIR \"STRICT_FLAGS\"" >&2; exit 2; }
root=$1
probe=$2
out=$3
strict=$4
CXX=${ARM_CXX:-arm-none-eabi-g++}
NM=${ARM_NM:-arm-none-eabi-nm}
if ! command -v "$CXX" >/dev/null 2>&1; then
  echo "SKIP: $CXX not found: the Cortex-M3 soft-float evidence needs the arm-none-eabi toolchain"
  exit 77
fi
toolchain=$root/tools/cmake/arm-none-eabi-m3.cmake
cpu=$(sed -n 's/^set(BCU_CPU_FLAGS "\(.*\)")$/\1/p' "$toolchain")
[ -n "$cpu" ] || { echo "$toolchain: no set(BCU_CPU_FLAGS \"...\") line" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"
if [ "$probe" = "--plant" ]; then
  probe=$out/plant.cpp
  cat >"$probe" <<'EOF'
#include <cstdint>
extern "C" int32_t fixed_q_probe_entry();
namespace {
volatile float g_f = 1.5f;
}
int32_t fixed_q_probe_entry() { return static_cast<int32_t>(g_f + g_f); }
EOF
  if sh "$0" "$root" "$probe" "$out/run" "$strict" >"$out/plant.log" 2>&1; then
    cat "$out/plant.log"
    echo "FAIL: the gate passed a probe with a float addition"
    exit 1
  fi
  if grep -q "__aeabi_fadd" "$out/plant.log"; then
    echo "selftest: the planted float addition fails the gate, naming __aeabi_fadd (as it must)"
    exit 0
  fi
  cat "$out/plant.log"
  echo "FAIL: the gate failed without naming __aeabi_fadd"
  exit 1
fi
[ -f "$probe" ] || { echo "$probe: no such probe source" >&2; exit 2; }
echo "cpu flags ($toolchain): $cpu"
# shellcheck disable=SC2086
build() { "$CXX" $cpu -O3 -ffunction-sections -fdata-sections -std=c++17 $strict -I "$root/firmware" -c "$1" -o "$2"; }
build "$probe" "$out/probe.o" || { echo "FAIL: $probe does not build for the M3" >&2; exit 2; }
build "$root/firmware/common/fixed_q.cpp" "$out/fixed_q.o" || { echo "FAIL: fixed_q.cpp does not build" >&2; exit 2; }
# shellcheck disable=SC2086
"$CXX" $cpu -nostdlib -Wl,--gc-sections -Wl,-e,fixed_q_probe_entry -Wl,--undefined=fixed_q_probe_entry \
  "$out/probe.o" "$out/fixed_q.o" -lgcc -o "$out/probe.elf" || { echo "FAIL: the probe does not link" >&2; exit 2; }
float_re='__aeabi_[fd]|__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|un)[sd]f[23]|__(float|fix)[a-z]*[sd]f|__extendsfdf2|__truncdfsf2'
found=$( { "$NM" -u "$out/probe.o" "$out/fixed_q.o"; "$NM" "$out/probe.elf"; } | awk '{ print $NF }' \
         | grep -E "$float_re" | sort -u || true)
helpers=$("$NM" "$out/probe.elf" | awk '$2 == "T" || $2 == "t" { print $3 }' | grep -E '^__aeabi_|^__' | sort -u \
          | tr '\n' ' ')
echo "image $out/probe.elf: integer runtime helpers linked: ${helpers:-none}"
if [ -n "$found" ]; then
  echo "FAIL: soft-float routines referenced by the fixed-point code on the Cortex-M3:"
  echo "$found" | sed 's/^/  /'
  exit 1
fi
echo "fixed-point probe on the Cortex-M3 (soft-float ABI): no __aeabi_f*/__aeabi_d* or soft-float routine"
