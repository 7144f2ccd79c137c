#!/bin/sh
# Self-test of the image gate (tools/gates/check_image.sh): proves that it FAILS on planted violations.
# Usage: gate_selftest.sh symbols CXX "CPU FLAGS"
#          compiles one tiny object per forbidden construct (heap, _sbrk, operator new, static-init guard,
#          double-precision soft-float, unwinder, exception throw, dynamic initialiser) with the cross compiler
#          and checks that the gate exits non-zero naming the symbol (or .init_array); a clean object must pass.
#        gate_selftest.sh stack IMAGE.elf CI_DIR... --isr HANDLER...
#          measures the worst stack path of the real image, then checks that the gate passes with the budget set
#          to exactly that figure and fails, naming the budget, with the budget one byte below it.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
gate="$here/check_image.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/bcu_gate_selftest.XXXXXX")
trap 'rm -rf "$work"' EXIT
fails=0
ok() { echo "gate self-test: ok   $1"; }
ko() { echo "gate self-test: FAIL $1"; fails=$((fails + 1)); }

case "$1" in
symbols)
  cxx=$2
  cpu=$3
  # name | expected text in the gate output | extra compiler flags | source
  plant() {
    name=$1 want=$2 extra=$3
    cat > "$work/$name.cpp"
    # shellcheck disable=SC2086
    if ! "$cxx" $cpu -Os -std=c++17 $extra -c "$work/$name.cpp" -o "$work/$name.o" 2> "$work/$name.cc.log"; then
      ko "$name: planted object does not compile: $(cat "$work/$name.cc.log")"
      return
    fi
    rc=0
    sh "$gate" "$work/$name.o" > "$work/$name.log" 2>&1 || rc=$?
    if [ "$want" = PASS ]; then
      if [ $rc -eq 0 ]; then ok "$name: clean object passes"; else ko "$name: clean object rejected: $(cat "$work/$name.log")"; fi
    elif [ $rc -eq 0 ]; then
      ko "$name: gate passed an object containing $want"
    elif grep -q -- "$want" "$work/$name.log"; then
      ok "$name: gate exit $rc, names $want"
    else
      ko "$name: gate failed but does not name $want: $(cat "$work/$name.log")"
    fi
  }
  plant clean PASS "-fno-exceptions -fno-rtti" <<'SRC'
float scale(float a, float b) { return a * b + 1.0f; }
SRC
  case "$cpu" in
  *float-abi=soft*)
    # The FPU-less target's gate (BCU_GATE_NO_SOFT_FLOAT=1) must name a single-precision soft-float call.
    BCU_GATE_NO_SOFT_FLOAT=1
    export BCU_GATE_NO_SOFT_FLOAT
    plant soft_float '^  __aeabi_fmul$' "-fno-exceptions -fno-rtti" <<'SRC'
float scale(float a, float b) { return a * b; }
SRC
    unset BCU_GATE_NO_SOFT_FLOAT
    ;;
  esac
  plant malloc '^  malloc$' "-fno-exceptions" <<'SRC'
#include <cstdlib>
void* grab() { return std::malloc(16); }
SRC
  plant sbrk '^  _sbrk$' "-fno-exceptions" <<'SRC'
extern "C" void* _sbrk(int incr);
void* grow() { return _sbrk(64); }
SRC
  plant operator_new '^  _Znwj$' "-fno-exceptions" <<'SRC'
int* make() { return new int(3); }
SRC
  plant static_guard '^  __cxa_guard_acquire$' "-fno-exceptions" <<'SRC'
int seed();
int cached() { static int value = seed(); return value; }
SRC
  plant double_softfloat '^  __aeabi_dadd$' "-fno-exceptions" <<'SRC'
double add(double a, double b) { return a + b; }
SRC
  plant unwind '^  _Unwind_Resume$' "-fno-exceptions" <<'SRC'
extern "C" void _Unwind_Resume(void* exception_object);
void resume(void* e) { _Unwind_Resume(e); }
SRC
  plant throw '^  __cxa_throw$' "-fexceptions" <<'SRC'
void fail_hard(int code) { throw code; }
SRC
  plant dynamic_init '.init_array is' "-fno-exceptions" <<'SRC'
int seed();
int g_value = seed();
SRC
  ;;
stack)
  shift
  image=$1
  shift
  rc=0
  out=$(sh "$gate" "$image" "$@") || rc=$?
  worst=$(echo "$out" | sed -n 's/.*worst path \([0-9]*\) B.*/\1/p' | head -n 1)
  if [ $rc -ne 0 ] || [ -z "$worst" ]; then
    ko "stack: the real image must pass with the project budget first: $out"
  else
    ok "stack: measured worst path $worst B passes the project budget"
    for b in "$worst" $((worst - 1)); do
      sed "s/^stack_bytes *=.*/stack_bytes = $b/" "${BCU_GATE_BUDGETS:-$here/budgets.txt}" > "$work/budgets.txt"
      rc=0
      out=$(BCU_GATE_BUDGETS="$work/budgets.txt" sh "$gate" "$image" "$@") || rc=$?
      if [ "$b" -eq "$worst" ]; then
        if [ $rc -eq 0 ]; then ok "stack: budget $b B (= worst path) passes"; else ko "stack: budget $b B rejected: $out"; fi
      elif [ $rc -ne 0 ] && echo "$out" | grep -q "worst path $worst B (budget $b B)"; then
        ok "stack: budget $b B (1 B below the worst path) fails"
      else
        ko "stack: budget $b B below the worst path $worst B did not fail the gate: $out"
      fi
    done
  fi
  ;;
*)
  echo "usage: $0 symbols CXX 'CPU FLAGS' | stack IMAGE.elf CI_DIR... --isr HANDLER..." >&2
  exit 2
  ;;
esac
[ $fails -eq 0 ] || { echo "gate self-test: $fails check(s) failed"; exit 1; }
echo "gate self-test: PASS"
