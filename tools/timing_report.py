#!/usr/bin/env python3
"""Tick-timing report of the BCU firmware from a PIL instruction-count run.

Usage: timing_report.py TICK_CSV [--budget tools/timing_budget.txt] [--json OUT.json]

TICK_CSV comes from bcu_pil_timing (or sim::write_tick_timing_csv): tick, insns, law mix of the four wheels and,
when present, the unit brake mode. Prints max / mean instructions per tick, the split by active control-law mix
and by unit mode, the conversion to cycles (stated
CPI) and the margin against the 7 ms tick at the stated clock. Exits 1 when the worst tick exceeds the budget.
"""
import argparse
import csv
import json
import os
import sys


def read_budget(path):
    values = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if "=" in line:
                k, v = (s.strip() for s in line.split("=", 1))
                values[k] = float(v)
    for key in ("tick_period_us", "core_clock_hz", "cpi", "budget_fraction"):
        if key not in values:
            sys.exit(f"timing_report: {path} lacks {key}")
    return values


def print_split(title, column, groups):
    print(f"  by {title}:")
    print(f"    {column:<24}{'ticks':>8}{'max':>10}{'mean':>10}")
    for key in sorted(groups, key=lambda k: -max(groups[k])):
        g = groups[key]
        print(f"    {key:<24}{len(g):>8}{max(g):>10}{sum(g) / len(g):>10.1f}")


def summary(groups):
    return {k: {"ticks": len(v), "max": max(v), "mean": round(sum(v) / len(v), 1)} for k, v in groups.items()}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--budget", default=os.path.join(here, "timing_budget.txt"))
    ap.add_argument("--json", help="also write the figures as JSON (tick_insns_max, tick_insns_mean, ...)")
    args = ap.parse_args()

    b = read_budget(args.budget)
    rows = []
    with open(args.csv, encoding="utf-8") as f:
        for r in csv.DictReader(f):
            rows.append((int(r["tick"]), int(r["insns"]), r["laws"], r.get("mode") or ""))
    if not rows:
        sys.exit("timing_report: no ticks in " + args.csv)

    insns = [r[1] for r in rows]
    worst = max(rows, key=lambda r: r[1])
    mean = sum(insns) / len(insns)
    tick_cycles = b["tick_period_us"] * 1e-6 * b["core_clock_hz"]
    budget_cycles = tick_cycles * b["budget_fraction"]
    worst_cycles = worst[1] * b["cpi"]
    groups, modes = {}, {}
    for _, n, laws, mode in rows:
        groups.setdefault(laws, []).append(n)
        if mode:
            modes.setdefault(mode, []).append(n)

    print(f"BCU tick timing: {len(rows)} ticks (QEMU plugin, guest instructions from bcu_tick_begin to bcu_tick_end)")
    print(f"  instructions per tick: max {worst[1]} (tick {worst[0]}, laws {worst[2]}), mean {mean:.1f}")
    print_split("law mix of the four wheels", "laws", groups)
    if modes:
        print_split("unit brake mode", "mode", modes)
    print(f"  cycles at CPI {b['cpi']:g}: worst {worst_cycles:.0f}, mean {mean * b['cpi']:.0f}")
    clock_mhz = b["core_clock_hz"] / 1e6
    print(f"  at {clock_mhz:g} MHz a {b['tick_period_us'] / 1000:g} ms tick is {tick_cycles:.0f} cycles; worst tick uses "
          f"{100 * worst_cycles / tick_cycles:.2f} % ({worst_cycles / clock_mhz:.1f} us)")
    print(f"  budget {100 * b['budget_fraction']:g} % of the tick = {budget_cycles:.0f} cycles: margin "
          f"{budget_cycles - worst_cycles:.0f} cycles ({budget_cycles / worst_cycles:.1f}x)")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"tick_insns_max": worst[1], "tick_insns_mean": round(mean, 1), "ticks": len(rows),
                       "worst_tick": worst[0], "cpi": b["cpi"], "core_clock_hz": b["core_clock_hz"],
                       "worst_tick_cycles": round(worst_cycles), "budget_cycles": round(budget_cycles),
                       "by_law": summary(groups), "by_mode": summary(modes)}, f, indent=2)
    if worst_cycles > budget_cycles:
        print(f"FAIL: worst tick {worst_cycles:.0f} cycles exceeds the budget of {budget_cycles:.0f}")
        return 1
    max_insns = b.get("max_tick_instructions")
    if max_insns is not None:
        print(f"  instruction budget {max_insns:.0f} per tick: margin {max_insns - worst[1]:.0f}")
        if worst[1] > max_insns:
            print(f"FAIL: worst tick {worst[1]} instructions exceeds the budget of {max_insns:.0f}")
            return 1
    print("PASS: worst tick within budget")
    return 0


if __name__ == "__main__":
    sys.exit(main())
