#!/usr/bin/env python3
"""Run-by-run parity of the fixed-point build against the float32 build (firmware/common/FIXED_POINT.md).

Usage:
  tools/fixed_parity.py FLOAT_RUNS.csv FIXED_RUNS.csv [--list N] [--check]
  tools/fixed_parity.py --run CAMPAIGN.ini [--out DIR] [--jobs J] [--list N] [--check]

With --run, builds nothing: it runs build/host/tools/bcu_campaign and build/host-fixed/tools/bcu_campaign on the
campaign (default sim_host/campaigns/envelope.ini, 2 000 runs, seed 1) into DIR/float and DIR/fixed, then
compares their runs.csv. Prints the N runs of largest |delta e%|, then the summary: |delta e%| p99 and max,
|delta distance| p99 and max (percent of the float distance), runs locked > 0.1 s in one build only, runs whose
rc differs, and the fixed build's saturations. --check exits 1 when a target is missed (|delta e%| p99 <= 0.3,
max <= 1.0; |delta distance| p99 <= 0.5 %; no lock mismatch; no saturation). Bad input: exit 2 with a message.
"""
import argparse
import csv
import os
import subprocess
import sys

LOCK_S = 0.1
TARGETS = {"de_p99": 0.3, "de_max": 1.0, "dd_p99_pct": 0.5}


def fail(msg):
    print("fixed_parity: " + msg, file=sys.stderr)
    sys.exit(2)


def read_runs(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    need = ["index", "rc", "efficiency_pct", "stopping_distance_m", "longest_lock_s"]
    if not rows or any(c not in rows[0] for c in need):
        fail("%s:1: expected a runs.csv with the columns %s" % (path, ", ".join(need)))
    return {int(r["index"]): r for r in rows}


def num(row, col, path):
    try:
        return float(row[col])
    except (TypeError, ValueError):
        return None


def quantile(values, q):
    if not values:
        return 0.0
    s = sorted(values)
    k = (len(s) - 1) * q
    lo = int(k)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def compare(float_csv, fixed_csv, list_n):
    a = read_runs(float_csv)
    b = read_runs(fixed_csv)
    if sorted(a) != sorted(b):
        fail("%s and %s hold different run indices (%d vs %d runs)" % (float_csv, fixed_csv, len(a), len(b)))
    diffs, lock_mismatch, rc_mismatch, saturated = [], [], [], []
    for i in sorted(a):
        ra, rb = a[i], b[i]
        if ra["rc"] != rb["rc"]:
            rc_mismatch.append(i)
        sat = int(rb.get("saturations") or 0)
        if sat > 0:
            saturated.append((i, sat))
        ea, eb = num(ra, "efficiency_pct", float_csv), num(rb, "efficiency_pct", fixed_csv)
        da, db = num(ra, "stopping_distance_m", float_csv), num(rb, "stopping_distance_m", fixed_csv)
        la, lb = num(ra, "longest_lock_s", float_csv), num(rb, "longest_lock_s", fixed_csv)
        if None in (ea, eb, da, db, la, lb):
            continue
        if (la > LOCK_S) != (lb > LOCK_S):
            lock_mismatch.append((i, la, lb))
        dd = 100.0 * abs(db - da) / da if da > 0.0 else 0.0
        diffs.append((abs(eb - ea), dd, i, ea, eb, da, db, la, lb, sat))
    if not diffs:
        fail("no run with figures in both files")
    diffs.sort(reverse=True)
    print("runs of largest |delta e%|: index  e%_float  e%_fixed  delta  dist_float  dist_fixed  delta%  lock_f  lock_x"
          "  sat")
    for d in diffs[:list_n]:
        print("  %5d  %8.3f  %8.3f  %+6.3f  %10.2f  %10.2f  %+6.3f  %6.3f  %6.3f  %d"
              % (d[2], d[3], d[4], d[4] - d[3], d[5], d[6], 100.0 * (d[6] - d[5]) / d[5], d[7], d[8], d[9]))
    de = [d[0] for d in diffs]
    dd = [d[1] for d in diffs]
    s = {"runs": len(diffs), "de_p50": quantile(de, 0.5), "de_p99": quantile(de, 0.99), "de_max": max(de),
         "dd_p50_pct": quantile(dd, 0.5), "dd_p99_pct": quantile(dd, 0.99), "dd_max_pct": max(dd),
         "lock_mismatch": lock_mismatch, "rc_mismatch": rc_mismatch, "saturated": saturated,
         "locks_float": sum(1 for d in diffs if d[7] > LOCK_S), "locks_fixed": sum(1 for d in diffs if d[8] > LOCK_S)}
    print("\nparity over %d runs (%s vs %s)" % (s["runs"], float_csv, fixed_csv))
    print("  |delta e%%|       p50 %.3f  p99 %.3f  max %.3f point   (targets p99 <= 0.3, max <= 1.0)"
          % (s["de_p50"], s["de_p99"], s["de_max"]))
    print("  |delta distance| p50 %.3f  p99 %.3f  max %.3f %%       (target p99 <= 0.5 %%)"
          % (s["dd_p50_pct"], s["dd_p99_pct"], s["dd_max_pct"]))
    print("  runs locked > %.1f s: float %d, fixed %d; in one build only: %d %s"
          % (LOCK_S, s["locks_float"], s["locks_fixed"], len(lock_mismatch),
             " ".join("%d(%.3f/%.3f)" % m for m in lock_mismatch)))
    print("  runs whose rc differs: %d %s" % (len(rc_mismatch), " ".join(str(i) for i in rc_mismatch)))
    print("  fixed-build runs with saturations: %d (total %d) %s"
          % (len(saturated), sum(n for _, n in saturated), " ".join("%d:%d" % t for t in saturated[:20])))
    return s


def met(s):
    return (s["de_p99"] <= TARGETS["de_p99"] and s["de_max"] <= TARGETS["de_max"]
            and s["dd_p99_pct"] <= TARGETS["dd_p99_pct"] and not s["lock_mismatch"] and not s["saturated"])


def run_both(campaign, out, jobs):
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    paths = []
    for preset, name in (("host", "float"), ("host-fixed", "fixed")):
        exe = os.path.join(root, "build", preset, "tools", "bcu_campaign")
        if not os.access(exe, os.X_OK):
            fail("%s missing: cmake --preset %s && cmake --build --preset %s" % (exe, preset, preset))
        d = os.path.join(out, name)
        print("fixed_parity: %s %s --jobs %d --out %s" % (exe, campaign, jobs, d), flush=True)
        rc = subprocess.call([exe, campaign, "--jobs", str(jobs), "--out", d], stdout=subprocess.DEVNULL)
        if rc != 0:
            fail("%s exited %d" % (exe, rc))
        paths.append(os.path.join(d, "runs.csv"))
    return paths


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="*", help="FLOAT_RUNS.csv FIXED_RUNS.csv")
    ap.add_argument("--run", metavar="CAMPAIGN.ini", help="run the campaign on both builds first")
    ap.add_argument("--out", default="/tmp/bcu_fixed_parity", help="folder of the two campaigns (--run)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--list", type=int, default=10, help="runs of largest |delta e%%| to print")
    ap.add_argument("--check", action="store_true", help="exit 1 when a target is missed")
    args = ap.parse_args()
    if args.run:
        if args.files:
            fail("give either --run CAMPAIGN.ini or two runs.csv, not both")
        files = run_both(args.run, args.out, args.jobs)
    elif len(args.files) == 2:
        files = args.files
    else:
        fail("expected FLOAT_RUNS.csv FIXED_RUNS.csv, or --run CAMPAIGN.ini")
    s = compare(files[0], files[1], args.list)
    ok = met(s)
    print("  targets: %s" % ("met" if ok else "NOT met"))
    return 1 if (args.check and not ok) else 0


if __name__ == "__main__":
    sys.exit(main())
