#!/bin/sh
# bcu_sim as a user runs it, against the README's contract: exit 0 run completed, 1 run failed (outputs written,
# summary.json valid JSON with an "error"), 2 bad command line / scenario (also inputs the run would ignore) /
# output folder / missing PIL image or QEMU (refused before the run, nothing written, no half-made folders). No
# shell ever sees a user's path. Write failures and reused folders: output_faults_check.sh.
# Usage: cli_check.sh BCU_SIM SOURCE_DIR WORK_DIR
set -eu
sim=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
dry="$src/sim_host/scenarios/rto_dry.ini"
fail() { echo "FAIL: $*"; exit 1; }

# expect_refused NAME EXPECTED_STDERR_TEXT ARGS...: exit 2, the message, nothing new under $work/out_*.
expect_refused() {
  name=$1; text=$2; shift 2
  before=$(find "$work" | sort | md5sum)
  set +e
  "$@" > "$work/$name.stdout" 2> "$work/$name.stderr"
  rc=$?
  set -e
  [ $rc -eq 2 ] || { cat "$work/$name.stderr"; fail "$name: exit $rc, expected 2"; }
  grep -qF -- "$text" "$work/$name.stderr" || { cat "$work/$name.stderr"; fail "$name: message lacks '$text'"; }
  rm -f "$work/$name.stdout" "$work/$name.stderr"
  after=$(find "$work" | sort | md5sum)
  [ "$before" = "$after" ] || { find "$work"; fail "$name: wrote something"; }
}

printf '[scenario]\nname = bad\n[maneuver]\nv0_mps = fast\nv_end_mps = 10\n' > "$work/bad.ini"
expect_refused bad_value "bad.ini:4: expected a decimal number" "$sim" "$work/bad.ini" --out "$work/out_bad" --no-plots
printf '[scenario]\nname = hex\n[maneuver]\nv0_mps = 0x46\nv_end_mps = 10\n' > "$work/hex.ini"
expect_refused hex "hex.ini:4: expected a decimal number" "$sim" "$work/hex.ini" --out "$work/out_hex" --no-plots
printf '[scenario]\nname = late\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\nmax_time_s = 20\n[faults]\ninject = 25s 0 sensor_open\n' > "$work/late.ini"
expect_refused late_fault "late.ini:8: expected the fault within the run" "$sim" "$work/late.ini" --out "$work/out_late"
expect_refused directory "expected a scenario file, got a directory" "$sim" "$src/sim_host/scenarios" --out "$work/out_dir"
expect_refused flag_as_value "--out needs a directory, got '--no-plots'" "$sim" "$dry" --out --no-plots
[ ! -e ./--no-plots ] || fail "a folder named --no-plots was made"
expect_refused uart_alone "--uart needs --pil" "$sim" "$dry" --uart --out "$work/out_uart"
expect_refused noinsn_alone "--no-insn needs --pil" "$sim" "$dry" --no-insn --out "$work/out_noinsn"
expect_refused unwritable "cannot create /proc/x" "$sim" "$dry" --out /proc/x --no-plots
long=$(printf '%0300d' 0)
expect_refused half_made "cannot create $work/out_new1/new2/" "$sim" "$dry" --out "$work/out_new1/new2/$long" --no-plots
printf 'x' > "$work/plain_file"
expect_refused file_parent "exists and is not a folder" "$sim" "$dry" --out "$work/plain_file/sub" --no-plots
rm -f "$work/plain_file"
BCU_PIL_IMAGE=/nonexistent/bcu.elf expect_refused pil_no_image "PIL image not found: /nonexistent/bcu.elf" \
  "$sim" "$dry" --pil --out "$work/out_pil"
BCU_PIL_IMAGE="$dry" BCU_QEMU=/nonexistent/qemu-system-arm expect_refused pil_no_qemu "QEMU not found" \
  "$sim" "$dry" --pil --no-insn --out "$work/out_pil"

# Inputs the run would ignore or misread, and a stop too short to measure: file:line, the value, what was expected.
hd='[scenario]\nname = t\nmodel = single_wheel\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n'
printf "$hd[aircraft]\nthrust_N = 5000\n" > "$work/sw_thrust.ini"
expect_refused sw_thrust "sw_thrust.ini:8: expected no aircraft.thrust_N with model = single_wheel" "$sim" "$work/sw_thrust.ini" --out "$work/out_x" --no-plots
printf "$hd[runway]\nsegment = 0 dry ice\n" > "$work/sw_split.ini"
expect_refused sw_split "sw_split.ini:8: expected one condition per runway.segment with model = single_wheel" "$sim" "$work/sw_split.ini" --out "$work/out_x" --no-plots
printf "$hd[crew]\npilot = hands_off\n" > "$work/sw_pilot.ini"
expect_refused sw_pilot "sw_pilot.ini:8: expected no crew.pilot with model = single_wheel" "$sim" "$work/sw_pilot.ini" --out "$work/out_x" --no-plots
printf "$hd[crew]\nbrake_enable = false\npedal_01 = 0.5\npedal_profile = 0 0 3 1\n" > "$work/pedals.ini"
expect_refused pedals "pedals.ini:9: expected crew.pedal_01 or crew.pedal_profile, not both" "$sim" "$work/pedals.ini" --out "$work/out_x" --no-plots
printf "$hd[faults]\ninject = 3s 0.0 sensor_open\n" > "$work/wheel_dec.ini"
expect_refused wheel_decimal "wheel_dec.ini:8: expected faults.inject" "$sim" "$work/wheel_dec.ini" --out "$work/out_x" --no-plots
printf "$hd[faults]\ninject = 3s all tick_overrun 1.5\n" > "$work/overrun.ini"
expect_refused overrun_decimal "overrun.ini:8: expected an integer level in [1, 4294967295] for fault class tick_overrun, got '1.5'" "$sim" "$work/overrun.ini" --out "$work/out_x" --no-plots
printf '[scenario]\nname = t\nseed = -1\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n' > "$work/seed.ini"
expect_refused seed "seed.ini:3: expected scenario.seed to be an integer in [0, 4294967295], got '-1'" "$sim" "$work/seed.ini" --out "$work/out_x" --no-plots
printf '[scenario]\nname = t\n[maneuver]\nv0_mps = 70\nv_end_mps = 69.99\n' > "$work/close.ini"
expect_refused v_end_close "close.ini:5: expected maneuver.v_end_mps at least 1 m/s below maneuver.v0_mps = 70 (a shorter stop gives no braking figures), got 69.99" "$sim" "$work/close.ini" --out "$work/out_x" --no-plots

# Exit 1: the run fails; outputs are written and summary.json is JSON with the error.
printf '[scenario]\nname = short\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\nmax_time_s = 2\n' > "$work/short.ini"
set +e
"$sim" "$work/short.ini" --out "$work/out_short" --no-plots > /dev/null 2> "$work/short.stderr"
rc=$?
set -e
[ $rc -eq 1 ] || fail "short run: exit $rc, expected 1"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['error'] and not d['reached_v_end'], d" \
  "$work/out_short/summary.json" || fail "summary.json of a failed run is not JSON with an error"

# A fault after v_end: a warning, exit 0.
printf '[scenario]\nname = after\nmodel = aircraft\n[maneuver]\nv0_mps = 70\nv_end_mps = 10\n[faults]\ninject = 100s 0 sensor_open\n' > "$work/after.ini"
"$sim" "$work/after.ini" --out "$work/out_after" --no-plots > /dev/null 2> "$work/after.stderr" || fail "fault after v_end: not exit 0"
grep -q "after.ini:8: fault sensor_open never applied" "$work/after.stderr" || { cat "$work/after.stderr"; fail "no warning"; }

# No shell between the tool and the path: $( ), a backtick, a quote and a space in --out run nothing.
marker="$work/PWNED"
odd="$work/out_x\$(touch $marker)\`touch $marker.2\`\"q s"
plots=--no-plots
py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3   # the interpreter bcu_sim starts
if "$py" -c "import matplotlib" 2>/dev/null; then plots=""; fi
"$sim" "$dry" --out "$odd" $plots > /dev/null || fail "run into an odd folder name failed"
[ ! -e "$marker" ] && [ ! -e "$marker.2" ] || fail "a command in --out was executed"
[ -f "$odd/summary.json" ] || fail "summary.json not written into the odd folder"
if [ -z "$plots" ]; then
  for p in speeds slip aircraft_speed grip_moment; do [ -f "$odd/$p.png" ] || fail "$p.png not written into the odd folder"; done
fi

# Same scenario twice, same bytes.
"$sim" "$dry" --out "$work/a" --no-plots > /dev/null
"$sim" "$dry" --out "$work/b" --no-plots > /dev/null
cmp "$work/a/summary.json" "$work/b/summary.json"
cmp "$work/a/trace.csv" "$work/b/trace.csv"
! ls "$work/a" | grep -q '\.tmp$\|probe' || fail "temporary file left behind"
echo "cli: every refusal exits 2 and writes nothing; failed run exits 1 with JSON; no shell on --out; runs byte-identical"
