#!/usr/bin/env python3
"""Plots of one bcu_sim run in the style of the paper's Figures 9 and 10.

usage: plot_run.py RUN_DIR [--wheel N]
Reads RUN_DIR/trace.csv, writes RUN_DIR/speeds.png (aircraft and wheel speeds), slip.png (setpoint, true and
estimated slip, active law), aircraft_speed.png (true and estimated aircraft speed) and grip_moment.png
(true and estimated grip moment). A landing run (trace with the landing columns) also gets landing.png: lateral
offset and heading, per-side brake torque (left wheels 0+1, right 2+3), deceleration against the autobrake target.
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, run, name):
    """One figure into RUN_DIR; BCU_TEST_WRITE_FAULT=<name> makes it fail as a full disk would (tests)."""
    if os.environ.get("BCU_TEST_WRITE_FAULT") == name:
        raise OSError("write failed: %s (BCU_TEST_WRITE_FAULT)" % os.path.join(run, name))
    fig.savefig(os.path.join(run, name), dpi=110)


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head, data = rows[0], rows[1:]
    cols = {h: [] for h in head}
    for r in data:
        for h, v in zip(head, r):
            cols[h].append(float(v))
    return cols


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    run = argv[1]
    wheel = int(argv[argv.index("--wheel") + 1]) if "--wheel" in argv else 0
    c = load(os.path.join(run, "trace.csv"))
    w = "w%d_" % wheel
    if w + "slip_true" not in c:
        print("plot_run.py: no wheel %d in trace" % wheel, file=sys.stderr)
        return 2
    t = c["time_s"]
    name = os.path.basename(os.path.normpath(run))
    r = 0.55

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, c["v_true_mps"], label="aircraft speed v (true)")
    ax.plot(t, [x * r for x in c[w + "omega_true_rad_s"]], label="wheel speed r·ω (true, wheel %d)" % wheel)
    ax.plot(t, [x * r for x in c[w + "omega_meas_rad_s"]], "--", lw=0.8, label="r·ω_m (speedometer)")
    ax.set_xlabel("time [s]"); ax.set_ylabel("speed [m/s]"); ax.grid(True); ax.legend()
    ax.set_title("%s: aircraft and wheel speeds (cf. Fig. 9a)" % name)
    fig.tight_layout(); save(fig, run, "speeds.png"); plt.close(fig)

    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8, 5), sharex=True, gridspec_kw={"height_ratios": [4, 1]})
    ax.plot(t, c[w + "slip_setpoint"], "k--", label="setpoint λc")
    ax.plot(t, c[w + "slip_true"], label="realised slip λ")
    ax.plot(t, c[w + "slip_hat"], lw=0.8, label="estimated slip λ̂ (eq. 45)")
    ax.set_ylim(0, max(0.3, min(1.0, max(c[w + "slip_true"]) * 1.1)))
    ax.set_ylabel("slip [-]"); ax.grid(True); ax.legend(loc="upper right")
    ax.set_title("%s: slip control and estimation (cf. Fig. 9b)" % name)
    ax2.step(t, [1 if x == 2 else 0 for x in c[w + "law"]], where="post", color="tab:red")
    ax2.set_ylabel("NDI"); ax2.set_xlabel("time [s]"); ax2.set_yticks([0, 1]); ax2.grid(True)
    fig.tight_layout(); save(fig, run, "slip.png"); plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, c["v_true_mps"], label="v (true)")
    ax.plot(t, c["v_hat_mps"], "--", label="v̂ (eq. 44)")
    ax.set_xlabel("time [s]"); ax.set_ylabel("aircraft speed [m/s]"); ax.grid(True); ax.legend()
    ax.set_title("%s: aircraft speed estimate (cf. Fig. 10c)" % name)
    fig.tight_layout(); save(fig, run, "aircraft_speed.png"); plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, [x / 1000 for x in c[w + "psi_true_Nm"]], label="Ψ (true)")
    ax.plot(t, [x / 1000 for x in c[w + "psi_hat_Nm"]], lw=0.8, label="Ψ̂ (ESO, eq. 41)")
    ax.plot(t, [x / 1000 for x in c[w + "torque_applied_Nm"]], lw=0.8, label="brake torque applied")
    ax.set_xlabel("time [s]"); ax.set_ylabel("moment [kNm]"); ax.grid(True); ax.legend()
    ax.set_title("%s: grip moment (cf. Fig. 10d)" % name)
    fig.tight_layout(); save(fig, run, "grip_moment.png"); plt.close(fig)
    names = "speeds.png slip.png aircraft_speed.png grip_moment.png"
    if "lateral_m" in c:
        landing_plot(run, name, t, c)
        names += " landing.png"
    print("  plots: " + names)
    return 0


def landing_plot(run, name, t, c):
    fig, (ax, ax2, ax3) = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax.plot(t, c["lateral_m"], label="lateral offset [m] (right +)")
    ax.set_ylabel("offset [m]"); ax.grid(True)
    axh = ax.twinx()
    axh.plot(t, c["heading_deg"], color="tab:orange", lw=0.8, label="heading error [deg] (nose right +)")
    axh.plot(t, c["nose_steer_deg"], color="tab:green", lw=0.6, label="nose-wheel steering [deg]")
    axh.set_ylabel("angle [deg]")
    lines = ax.get_legend_handles_labels()
    lines2 = axh.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper left", fontsize=8)
    ax.set_title("%s: lateral offset and heading" % name)
    left = [(a + b) / 1000 for a, b in zip(c["w0_torque_applied_Nm"], c["w1_torque_applied_Nm"])]
    right = [(a + b) / 1000 for a, b in zip(c["w2_torque_applied_Nm"], c["w3_torque_applied_Nm"])]
    ax2.plot(t, left, label="left wheels 0+1")
    ax2.plot(t, right, label="right wheels 2+3")
    ax2.set_ylabel("brake torque [kNm]"); ax2.grid(True); ax2.legend(loc="upper right", fontsize=8)
    ax3.plot(t, c["decel_mps2"], label="deceleration (true, 0.25 s window)")
    ax3.plot(t, [x / 1e5 for x in c["main_gear_load_N"]], lw=0.7, label="main-gear load [100 kN]")
    ax3.plot(t, [x / 1e5 for x in c["nose_gear_load_N"]], lw=0.7, label="nose-gear load [100 kN]")
    ax3.set_ylabel("[m/s^2]"); ax3.set_xlabel("time [s]"); ax3.grid(True); ax3.legend(loc="upper right", fontsize=8)
    fig.tight_layout(); save(fig, run, "landing.png"); plt.close(fig)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
