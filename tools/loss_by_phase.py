#!/usr/bin/env python3
"""Split a run's braking loss (eq. 47: 1 - sum mu / sum mu_max over the braked wheels) by phase.

    tools/loss_by_phase.py RUN_DIR/trace.csv [--until-m X]

Phases, per wheel and tick while the aircraft is faster than v_end (10 m/s here, the issue's):
  onset  the first ONSET_S of braking;
  probe  within PROBE_S after the wheel's command last fell to zero (a reference probe or an NDI dump);
  rest   the rest.
--until-m X counts only the ticks before the aircraft has covered X m since brake onset (the first runway strip).
Prints e% and each phase's share of the loss, in percent of the ideal (they add up to 100 - e%).
"""
import csv
import sys

ONSET_S = 0.6
PROBE_S = 0.8
V_END_MPS = 10.0


def fail(msg):
    sys.stderr.write("loss_by_phase: " + msg + "\n")
    sys.exit(2)


def main(argv):
    args = argv[1:]
    until_m = None
    if "--until-m" in args:
        i = args.index("--until-m")
        try:
            until_m = float(args[i + 1])
        except (IndexError, ValueError):
            fail("--until-m expects a distance in metres")
        del args[i:i + 2]
    if len(args) != 1:
        fail("usage: loss_by_phase.py TRACE.csv [--until-m X]")
    path = args[0]
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            header = reader.fieldnames or []
            wheels = [w for w in range(8) if "w%d_mu" % w in header]
            need = ["time_s", "v_true_mps", "distance_m"] + [
                "w%d_%s" % (w, k) for w in wheels for k in ("mu", "mu_peak", "torque_cmd_Nm")]
            missing = [c for c in need if c not in header]
            if not wheels or missing:
                fail("%s:1: expected a bcu_sim trace.csv header (missing %s)" % (path, ", ".join(missing) or "w0_mu"))
            rows = list(enumerate(reader, start=2))
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    loss = {"onset": 0.0, "probe": 0.0, "rest": 0.0}
    ideal = 0.0
    onset_s = None
    x0 = None
    released_s = {w: None for w in wheels}
    prev_cmd = {w: 0.0 for w in wheels}
    for line, r in rows:
        try:
            t = float(r["time_s"])
            v = float(r["v_true_mps"])
            x = float(r["distance_m"])
            cmd = {w: float(r["w%d_torque_cmd_Nm" % w]) for w in wheels}
            mu = {w: (float(r["w%d_mu" % w]), float(r["w%d_mu_peak" % w])) for w in wheels}
        except (TypeError, ValueError):
            fail("%s:%d: expected numbers in every column" % (path, line))
        if v <= V_END_MPS:
            break
        if onset_s is None and any(c > 0.0 for c in cmd.values()):
            onset_s, x0 = t, x
        if onset_s is None:
            continue
        if until_m is not None and x - x0 > until_m:
            break
        for w in wheels:
            if cmd[w] == 0.0 and prev_cmd[w] > 0.0:
                released_s[w] = t
            prev_cmd[w] = cmd[w]
            used, peak = mu[w]
            ideal += peak
            if t < onset_s + ONSET_S:
                phase = "onset"
            elif released_s[w] is not None and t - released_s[w] < PROBE_S:
                phase = "probe"
            else:
                phase = "rest"
            loss[phase] += peak - used
    if ideal <= 0.0:
        fail("%s: no braking above %.0f m/s in the trace" % (path, V_END_MPS))
    total = sum(loss.values())
    print("e%% %.2f  loss: onset %.2f  probe %.2f  rest %.2f  (%% of the ideal)" % (
        100.0 * (1.0 - total / ideal), 100.0 * loss["onset"] / ideal, 100.0 * loss["probe"] / ideal,
        100.0 * loss["rest"] / ideal))


if __name__ == "__main__":
    main(sys.argv)
