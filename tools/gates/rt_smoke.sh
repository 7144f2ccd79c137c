#!/bin/sh
# Real-time image smoke test: boots IMAGE on QEMU MACHINE, waits for two status reports of the 7 ms SysTick loop
# on UART0 and checks that no tick overran. Exit 77 (skipped) when qemu-system-arm is missing.
# Usage: tools/gates/rt_smoke.sh IMAGE.elf MACHINE
set -eu
command -v qemu-system-arm >/dev/null 2>&1 || { echo "qemu-system-arm not found: skipped"; exit 77; }
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# -icount: guest time advances with executed instructions, so the measured tick cycles are deterministic (no
# overrun from host scheduling or from TCG translating the code on its first execution).
timeout 8 qemu-system-arm -M "$2" -icount shift=0 -display none -monitor none -serial stdio \
  -semihosting-config enable=on,target=native -kernel "$1" >"$log" 2>&1 &
pid=$!
i=0
while [ "$(grep -c '^rt tick=' "$log" || true)" -lt 2 ] && [ $i -lt 70 ]; do
  sleep 0.1
  i=$((i + 1))
done
kill "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
tr -d '\r' <"$log"
grep -q '^BCU real-time mode on' "$log" || { echo "FAIL: no banner"; exit 1; }
[ "$(grep -c '^rt tick=' "$log")" -ge 2 ] || { echo "FAIL: fewer than two status reports"; exit 1; }
if grep '^rt tick=' "$log" | grep -qv 'overruns=0'; then
  echo "FAIL: tick overrun reported"
  exit 1
fi
echo "PASS: real-time loop running, no overrun"
