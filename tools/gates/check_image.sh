#!/bin/sh
# Embedded gate on one linked Cortex-M image.
# Usage: tools/gates/check_image.sh IMAGE.elf [stack_usage.py arguments: CI_DIR... --isr HANDLER...]
# Fails (exit 1) when the image contains heap, exception/unwinding, static-init guard or double-precision
# soft-float code, has dynamic initialisers, or exceeds a budget of tools/gates/budgets.txt (flash, RAM,
# worst-path stack). BCU_GATE_BUDGETS selects another budget file (gate self-test).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
elf=$1
shift
budgets=${BCU_GATE_BUDGETS:-$here/budgets.txt}   # override: gate self-tests
NM=${NM:-arm-none-eabi-nm}
SIZE=${SIZE:-arm-none-eabi-size}
budget() { sed -n "s/^$1 *= *\([0-9]*\).*/\1/p" "$budgets"; }
status=0
name=$(basename "$elf")

# Defined or referenced symbols that must not exist in a BCU image.
forbidden='^(malloc|free|calloc|realloc|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|__wrap_.*|_Zn[wa].*|_Zd[la].*|__cxa_.*|_Unwind_.*|__gxx_personality.*|__aeabi_unwind_cpp_pr[0-9]|__aeabi_d.*|__aeabi_[fil]2d|__aeabi_d2.*|__(add|sub|mul|div|neg|extendsf|truncdfsf|fix|fixuns|float|floatun|cmp|eq|ne|lt|le|gt|ge|unord)df[0-9].*|__.*df2)$'
bad=$("$NM" "$elf" | awk '{print $NF}' | grep -E "$forbidden" | sort -u || true)
if [ -n "$bad" ]; then
  echo "$name: FAIL forbidden symbols (heap / exceptions / static-init guards / double soft-float):"
  echo "$bad" | sed 's/^/  /'
  status=1
fi

# An FPU-less target running the fixed-point build (BCU_GATE_NO_SOFT_FLOAT=1, the cortex-m3 preset): no
# single-precision soft-float routine either, so no floating-point operation runs on it at all.
if [ "${BCU_GATE_NO_SOFT_FLOAT:-0}" = 1 ]; then
  soft=$("$NM" "$elf" | awk '{print $NF}' | grep -E '^(__aeabi_f.*|__aeabi_[a-z0-9]*2f|__[a-z]*[sd]f[0-9]?)$' | sort -u || true)
  if [ -n "$soft" ]; then
    echo "$name: FAIL soft-float routines in an image that must run without floating point:"
    echo "$soft" | sed 's/^/  /'
    status=1
  else
    echo "$name: no soft-float routine (__aeabi_f*, __aeabi_d*, __*sf*/__*df*)"
  fi
fi

# Section sizes (Berkeley format is not enough: read the section table).
sections=$("$SIZE" -A "$elf")
sec() { echo "$sections" | awk -v s="$1" '$1 == s {print $2; f=1} END {if (!f) print 0}'; }
init_array=$(sec .init_array)
exidx=$(sec .ARM.exidx)
flash=$(( $(sec .isr_vector) + $(sec .text) + exidx + init_array + $(sec .data) ))
ram=$(( $(sec .data) + $(sec .bss) ))
if [ "$init_array" -ne 0 ]; then
  echo "$name: FAIL .init_array is $init_array bytes: a static object needs dynamic initialisation"
  status=1
fi
fb=$(budget flash_bytes)
rb=$(budget ram_bytes)
echo "$name: flash $flash B (budget $fb), RAM $ram B without stack (budget $rb), .ARM.exidx $exidx B"
[ "$flash" -le "$fb" ] || { echo "$name: FAIL flash over budget"; status=1; }
[ "$ram" -le "$rb" ] || { echo "$name: FAIL RAM over budget"; status=1; }

if [ $# -gt 0 ]; then
  rc=0
  report=$(python3 "$here/stack_usage.py" "$@" --budget "$(budget stack_bytes)") || rc=$?
  echo "$report" | sed "s/^/$name: /"
  [ $rc -eq 0 ] || status=1
fi
[ $status -eq 0 ] && echo "$name: PASS"
exit $status
