#!/usr/bin/env python3
"""Regenerates every figure table of the README and the design notes from the commands that produce them.

  python3 tools/refresh_figures.py [--cheap | --long] [--only NAME[,NAME...]] [--check] [--jobs J]
                                   [--build DIR] [--cross-root DIR] [--campaigns INI ...]

A table lives between two markers in any Markdown file of the tree:

  <!-- figures:NAME begin -->
  ... generated: the command, then the table ...
  <!-- figures:NAME end -->

and is rewritten whole from the machine-readable output of its command (summary.json, campaign.json, the PIL
timing report's JSON, the image gate's size line), with the command printed above it. The README's `glance`
table holds one row per headline figure with its command; a run updates the rows of the figures it made and keeps
the others. Figures:

  cheap  table1       the paper's Table 1 RTOs (bcu_sim, summary.json)                          ~2 s
         image-sizes  flash and RAM of the Cortex-M4F and M7 images (tools/gates/check_image.sh)  needs the images
         pil-tick     worst and mean M4F tick in PIL (bcu_sim --pil, timing report)              ~1 min, needs QEMU
  long   campaign-<name> for each campaign INI (bcu_campaign, campaign.json)                      minutes each
         fixed        the fixed-point build beside the float one (tools/figures_fixed.py)        ~4 min, needs both

--cheap runs the cheap ones, --long the campaigns, neither both. --campaigns lists the campaign INIs (default: the
envelope, envelope_inertial, faults, paper, landing, landing_wheel_only and system_faults campaigns of sim_host/campaigns/); a missing one is skipped with
a message. --check writes nothing: it exits 1 when a committed table differs from a fresh run (and prints both),
77 when every figure asked for had to be skipped (an image or QEMU missing), 0 otherwise. Exit 2 on a bad command
line or a marker without its end.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import figures_fixed     # tools/figures_fixed.py, beside this script
import figures_landing   # tools/figures_landing.py, beside this script

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHEAP = ["table1", "image-sizes", "pil-tick"]
DEFAULT_CAMPAIGNS = ["envelope", "envelope_inertial", "faults", "paper", "landing", "landing_wheel_only", "system_faults"]
MARKER = re.compile(r"<!-- figures:([A-Za-z0-9_.-]+) (begin|end) -->")
GLANCE = "glance"
# The paper's Table 1 (70 -> 10 m/s, A320-class aircraft): e%, realised and minimum distance.
PAPER = {"rto_dry": (95.67, 571.0, 535.0), "rto_dry_to_very_wet": (94.51, 1095.0, 1000.0)}
IMAGES = [("cortex-m4f", "an386", "Cortex-M4F"), ("cortex-m7", "an500", "Cortex-M7")]


class Skip(Exception):
    """A figure that cannot be made on this machine (an image or QEMU missing)."""


# Where the builds are, and how a command names them (the presets' folders, whatever folder this run used).
SHOWN_AS = {}


def die(message, status=2):
    print(f"refresh_figures: {message}", file=sys.stderr)
    sys.exit(status)


def run(cmd, cwd=ROOT):
    """Runs cmd (an argument vector); its stdout, or exit 1 with its output when it fails."""
    res = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=False)
    if res.returncode != 0:
        die(f"{' '.join(cmd)} failed ({res.returncode}):\n{res.stdout}{res.stderr}", 1)
    return res.stdout


def shown(cmd):
    """A command as a reader types it: builds as their preset folders, other paths relative to the source tree."""
    def one(c):
        for real, name in SHOWN_AS.items():
            if c == real or c.startswith(real + os.sep):
                return name + c[len(real):]
        return os.path.relpath(c, ROOT) if os.path.isabs(c) and c.startswith(ROOT + os.sep) else c
    return " ".join(one(c) for c in cmd)


def table(header, rows):
    """A Markdown table; a column whose cells are all numbers is right-aligned."""
    def numeric(i):
        return all(str(r[i]) == "-" or re.fullmatch(r"[-+<>= .0-9/%]*[0-9][-+ .0-9/%]*", str(r[i])) for r in rows)
    rule = "|" + "|".join("---:" if i > 0 and numeric(i) else "---" for i in range(len(header))) + "|"
    return ["| " + " | ".join(header) + " |", rule] + ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]


class Figure:
    """One generated table: its command text, its lines, and its rows of the glance table."""

    def __init__(self, command, lines, glance):
        self.command, self.lines, self.glance = command, lines, glance

    def block(self):
        return [f"`{self.command}`", ""] + self.lines


def fig_table1(opt, tmp):
    cols, cmds = [], []
    for name in PAPER:
        out = os.path.join(tmp, name)
        cmd = [os.path.join(opt.build, "sim_host", "bcu_sim"), f"sim_host/scenarios/{name}.ini", "--no-plots",
               "--out", out]
        run(cmd)
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            cols.append(json.load(f))
        cmds.append(shown(cmd[:-1]) + " DIR")
    paper = list(PAPER.values())

    def row(label, p, fmt, key):
        return [label] + [c for i, s in enumerate(cols) for c in (p[i], fmt.format(key(s)))]

    ndi = lambda s: 100.0 * sum(w["ndi_share"] for w in s["wheels"]) / len(s["wheels"])
    rows = [row("e% [%] (eq. 47)", [f"{p[0]:.2f}" for p in paper], "{:.2f}", lambda s: s["efficiency_pct"]),
            row("Realised braking distance [m]", [f"{p[1]:.0f}" for p in paper], "{:.1f}",
                lambda s: s["stopping_distance_m"]),
            row("Minimum braking distance attainable [m]", [f"{p[2]:.0f}" for p in paper], "{:.1f}",
                lambda s: s["min_distance_m"]),
            row("Realised / minimum", [f"{p[1] / p[2]:.4f}" for p in paper], "{:.4f}", lambda s: s["distance_ratio"]),
            row("Longest wheel lock (slip >= 0.9) [s]", ["< 0.1", "< 0.1"], "{:.3f}", lambda s: s["max_lock_s"]),
            row("Time with NDI active [%]", ["-", "-"], "{:.1f}", ndi),
            row("Max aircraft-speed estimate error [%]", ["-", "-"], "{:.2f}", lambda s: s["max_speed_error_pct"])]
    lines = table(["Table 1 (70 -> 10 m/s)", "Dry: paper", "Dry: ours", "Dry -> very wet: paper",
                   "Dry -> very wet: ours"], rows)
    glance = [(f"Table 1, {label}: e% / distance ratio", f"{s['efficiency_pct']:.2f} % / {s['distance_ratio']:.4f}",
               cmd) for label, s, cmd in zip(["dry", "dry -> very wet"], cols, cmds)]
    return Figure(" ; ".join(cmds) + "  (summary.json)", lines, glance)


def image_sizes(elf):
    """Flash and RAM of a linked image as tools/gates/check_image.sh reports them (the gate's own line)."""
    res = subprocess.run(["sh", os.path.join(ROOT, "tools/gates/check_image.sh"), elf], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=False)
    m = re.search(r": flash (\d+) B \(budget (\d+)\), RAM (\d+) B without stack \(budget (\d+)\)", res.stdout)
    if m is None:
        die(f"no size line from check_image.sh {elf}:\n{res.stdout}", 1)
    return [int(g) for g in m.groups()]


def fig_image_sizes(opt, _tmp):
    rows, glance = [], []
    for preset, board, core in IMAGES:
        for kind in ("rt", "pil"):
            elf = os.path.join(opt.cross_root, preset, "hal", "cortex_m", f"bcu_{kind}_{board}.elf")
            if not os.path.exists(elf):
                raise Skip(f"image {shown([elf])} not built (cmake --preset {preset} && cmake --build --preset "
                           f"{preset})")
            flash, flash_budget, ram, ram_budget = image_sizes(elf)
            rows.append([f"`bcu_{kind}_{board}.elf` ({core}, {'flight' if kind == 'rt' else 'PIL'})",
                         f"{flash}", f"{flash_budget}", f"{ram}", f"{ram_budget}"])
            if kind == "rt":
                glance.append((f"{core} flight image: flash / RAM [B]", f"{flash} / {ram}",
                               f"tools/gates/check_image.sh build/{preset}/hal/cortex_m/bcu_rt_{board}.elf"))
    lines = table(["Image", "Flash [B]", "Budget", "RAM without stack [B]", "Budget"], rows)
    return Figure("tools/gates/check_image.sh build/<preset>/hal/cortex_m/IMAGE.elf  (its size line)", lines, glance)


def fig_pil_tick(opt, tmp):
    image = os.path.join(opt.cross_root, "cortex-m4f", "hal", "cortex_m", "bcu_pil_an386.elf")
    if shutil.which(os.environ.get("BCU_QEMU", "qemu-system-arm")) is None:
        raise Skip("qemu-system-arm not found")
    if not os.path.exists(image):
        raise Skip(f"PIL image {shown([image])} not built (cmake --preset cortex-m4f && cmake --build --preset "
                   "cortex-m4f)")
    out = os.path.join(tmp, "pil")
    cmd = [os.path.join(opt.build, "sim_host", "bcu_sim"), "sim_host/scenarios/rto_dry.ini", "--pil", "--no-plots",
           "--no-trace", "--out", out]
    run(cmd)
    js = os.path.join(tmp, "tick_timing.json")
    run([sys.executable, os.path.join(ROOT, "tools/timing_report.py"), os.path.join(out, "tick_timing.csv"),
         "--json", js])
    with open(js, encoding="utf-8") as f:
        t = json.load(f)
    command = shown(cmd[:-1]) + " DIR  (DIR/timing_report.txt)"
    clock_mhz = t["core_clock_hz"] / 1e6
    rows = [["Worst tick [instructions]", t["tick_insns_max"]], ["Mean tick [instructions]", t["tick_insns_mean"]],
            ["Ticks", t["ticks"]],
            [f"Worst tick [cycles at CPI {t['cpi']:g}]", t["worst_tick_cycles"]],
            [f"Worst tick [us at {clock_mhz:g} MHz]", f"{t['worst_tick_cycles'] / clock_mhz:.1f}"],
            ["Budget [cycles] (tools/timing_budget.txt)", t["budget_cycles"]]]
    glance = [("Worst / mean PIL tick, Cortex-M4F, 4 wheels [instructions]",
               f"{t['tick_insns_max']} / {t['tick_insns_mean']}", shown(cmd[:-1]) + " DIR")]
    return Figure(command, table(["Dry RTO in PIL (Cortex-M4F, QEMU)", "Value"], rows), glance)


def pct(d, key, keys, fmt):
    return " / ".join(fmt.format(d[key][k]) for k in keys)


def fig_campaign(opt, tmp, ini):
    name = os.path.splitext(os.path.basename(ini))[0]
    out = os.path.join(tmp, "campaign-" + name)
    cmd = [os.path.join(opt.build, "tools", "bcu_campaign"), os.path.relpath(ini, ROOT), "--jobs", str(opt.jobs),
           "--no-plots", "--out", out]
    print(f"refresh_figures: {shown(cmd[:-1])} DIR ...", file=sys.stderr)
    run(cmd)
    with open(os.path.join(out, "campaign.json"), encoding="utf-8") as f:
        c = json.load(f)
    rows = [["runs (failed, not reaching v_end)", f"{c['runs']} ({c['failed']}, {c['not_reached_v_end']})"],
            ["e% min / p1 / p5 / median", pct(c, "efficiency_pct", ["min", "p1", "p5", "median"], "{:.2f}")],
            ["distance ratio median / p95 / p99 / max",
             pct(c, "distance_ratio", ["median", "p95", "p99", "max"], "{:.4f}")],
            ["same runways at 98 % of the peak: ratio median / p99 / max",
             pct(c, "uniform_share_ratio", ["median", "p99", "max"], "{:.4f}")],
            ["runs with a lock > 0.1 s (within 0.5 s of a friction step down)",
             f"{c['locks_over_0_1s']} ({c['locks_over_0_1s_at_friction_step']})"],
            ["speed error above 20 m/s, p99 / max [%]", pct(c, "speed_err_max_pct", ["p99", "max"], "{:.2f}")],
            ["speed error below 20 m/s, p99 / max [m/s]", pct(c, "speed_err_max_mps", ["p99", "max"], "{:.2f}")]]
    command = shown(cmd[:-1]) + " DIR  (DIR/campaign.json)"
    e, r = c["efficiency_pct"], c["distance_ratio"]
    glance = [(f"Campaign {name} ({c['runs']} runs): e% p1 / median, ratio p99, locks > 0.1 s",
               f"{e['p1']:.2f} / {e['median']:.2f} %, {r['p99']:.4f}, {c['locks_over_0_1s']}",
               shown(cmd[:-3]))]
    if "landing" in c:   # e% and the ratio over LO, MED and MAX together say little: the landing rows instead
        landing_rows, glance = figures_landing.landing_figures(c["landing"], name, shown(cmd[:-3]))
        rows += landing_rows
    return Figure(command, table([f"Campaign {name}", "Value"], rows), glance)


def markdown_files():
    skip = {"build", "runs", ".git"}
    for top, dirs, files in os.walk(ROOT):
        dirs[:] = sorted(d for d in dirs if d not in skip and not d.startswith("."))
        for f in sorted(files):
            if f.endswith(".md"):
                yield os.path.join(top, f)


def split_blocks(path, text):
    """[(name or None, lines)]: the text around the marked blocks and the blocks' insides."""
    parts, cur, name = [], [], None
    for no, line in enumerate(text.split("\n"), 1):
        m = MARKER.search(line)
        if m and m.group(2) == "begin" and name is None:
            parts.append((None, cur + [line]))
            cur, name = [], m.group(1)
        elif m and m.group(2) == "end" and m.group(1) == name:
            parts.append((name, cur))
            cur, name = [line], None
        elif m:
            die(f"{os.path.relpath(path, ROOT)}:{no}: marker {m.group(0)} out of place (inside {name or 'no block'})")
        else:
            cur.append(line)
    if name is not None:
        die(f"{os.path.relpath(path, ROOT)}: <!-- figures:{name} begin --> has no end")
    parts.append((None, cur))
    return parts


def glance_block(old, figures):
    """The glance table: rows of the figures made now replace theirs, the others stay as committed."""
    rows, order = {}, []
    for line in old:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and len(cells) == 3 and cells[0] not in ("Figure", "---"):
            rows[cells[0]] = cells
            order.append(cells[0])
    for name, fig in figures.items():
        for key in [k for k in order if owner(k) == name]:
            del rows[key]
            order.remove(key)
        for key, value, cmd in fig.glance:
            rows[key] = [key, value, f"`{cmd}`"]
            order.append(key)
    pos = {k: i for i, k in enumerate(order)}
    order.sort(key=lambda k: (rank(owner(k)), pos[k]))
    return table(["Figure", "Value", "Command"], [rows[k] for k in order])


def owner(key):
    if key.startswith("Table 1"):
        return "table1"
    if key.startswith("Worst / mean PIL tick"):
        return "pil-tick"
    if "flight image" in key:
        return "image-sizes"
    m = re.match(r"Campaign (\S+) ", key)
    return "campaign-" + m.group(1) if m else "?"


def rank(name):
    names = ["table1"] + ["campaign-" + c for c in DEFAULT_CAMPAIGNS] + ["pil-tick", "image-sizes"]
    return names.index(name) if name in names else len(names)


def refresh(figures, check):
    """Rewrites (or, with check, compares) every marked block of a figure made now; the names of the stale ones.
    Every file is read and checked before any is written, so that a bad marker leaves the tree as it was."""
    stale, found, writes = [], set(), []
    for path in markdown_files():
        with open(path, encoding="utf-8") as f:
            text = f.read()
        if "<!-- figures:" not in text:
            continue
        out = []
        for name, lines in split_blocks(path, text):
            found.add(name)
            if name == GLANCE:
                new = glance_block(lines, figures)
            elif name in figures:
                new = figures[name].block()
            else:
                new = lines
            if name is not None and new != lines and check:
                stale.append(name)
                print(f"refresh_figures: {os.path.relpath(path, ROOT)}: table {name} is stale.\n  committed:\n    "
                      + "\n    ".join(lines) + "\n  fresh run:\n    " + "\n    ".join(new))
            out.extend(new)
        if "\n".join(out) != text:
            writes.append((path, "\n".join(out)))
    for path, text in ([] if check else writes):
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        print(f"refresh_figures: updated {os.path.relpath(path, ROOT)}")
    for name in sorted(set(figures) - found):
        print(f"refresh_figures: no <!-- figures:{name} begin --> block in any Markdown file: {name} not written")
        stale += [name] if check else []
    return sorted(set(stale))


def fig_fixed(opt, tmp):
    try:
        rows, commands = figures_fixed.fixed_rows(ROOT, opt.build, opt.cross_root, opt.jobs, tmp, run)
    except FileNotFoundError as why:
        raise Skip(str(why)) from why
    return Figure(" ; ".join(commands), table(["Figure", "float32", "Q31.32"], [list(r) for r in rows]), [])


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="refresh_figures.py", description=__doc__.split("\n")[0])
    ap.add_argument("--cheap", action="store_true", help="only Table 1, the image sizes and the PIL tick")
    ap.add_argument("--long", action="store_true", help="only the campaigns")
    ap.add_argument("--only", default="", help="comma-separated figure names (table1, image-sizes, pil-tick, "
                    "campaign-<name>)")
    ap.add_argument("--check", action="store_true", help="compare with the committed tables, write nothing")
    ap.add_argument("--jobs", type=int, default=2, help="campaign worker processes (default 2)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build", "host"), help="host build folder")
    ap.add_argument("--cross-root", default=os.path.join(ROOT, "build"), help="folder of the cross-build presets")
    ap.add_argument("--campaigns", nargs="*", default=None, help="campaign INIs (default: "
                    + ", ".join(DEFAULT_CAMPAIGNS) + " of sim_host/campaigns/)")
    opt = ap.parse_args(argv)
    if opt.cheap and opt.long:
        ap.error("--cheap and --long exclude each other (neither runs both)")
    return opt


def wanted(opt):
    """[(name, maker)] in order: the cheap figures, then one per campaign INI that exists."""
    inis = opt.campaigns if opt.campaigns is not None else [
        os.path.join(ROOT, "sim_host", "campaigns", c + ".ini") for c in DEFAULT_CAMPAIGNS]
    makers = {"table1": fig_table1, "image-sizes": fig_image_sizes, "pil-tick": fig_pil_tick}
    only = [n for n in opt.only.split(",") if n]
    todo = [] if opt.long else [(n, makers[n]) for n in CHEAP]
    no_campaigns = opt.cheap or bool(only and not any(n.startswith("campaign-") for n in only))
    for ini in ([] if no_campaigns else inis):
        ini = os.path.abspath(ini)
        if not os.path.exists(ini):
            print(f"refresh_figures: {shown([ini])} not found, skipped", file=sys.stderr)
            continue
        name = "campaign-" + os.path.splitext(os.path.basename(ini))[0]
        todo.append((name, lambda o, t, ini=ini: fig_campaign(o, t, ini)))
    if not opt.cheap and (not only or "fixed" in only):
        todo.append(("fixed", fig_fixed))
    unknown = [n for n in only if n not in CHEAP and n != "fixed" and not n.startswith("campaign-")]
    if unknown:
        die(f"unknown figure {unknown[0]} (table1, image-sizes, pil-tick, campaign-<name>)")
    return [(n, m) for n, m in todo if not only or n in only]


def main(argv):
    opt = parse_args(argv)
    SHOWN_AS[os.path.abspath(opt.build)] = "build/host"
    for preset, _board, _core in IMAGES:
        SHOWN_AS[os.path.join(os.path.abspath(opt.cross_root), preset)] = "build/" + preset
    todo = wanted(opt)
    figures, skipped = {}, 0
    with tempfile.TemporaryDirectory(prefix="bcu_figures_") as tmp:
        for name, maker in todo:
            try:
                figures[name] = maker(opt, tmp)
            except Skip as why:
                skipped += 1
                print(f"refresh_figures: {name} skipped: {why}", file=sys.stderr)
    stale = refresh(figures, opt.check)
    if opt.check and stale:
        print(f"refresh_figures: stale: {', '.join(stale)}; python3 tools/refresh_figures.py --only "
              f"{','.join(n for n in stale if n in figures) or ','.join(figures)} rewrites them")
        return 1
    if todo and skipped == len(todo):
        return 77 if opt.check else 0
    if opt.check:
        print(f"refresh_figures: {', '.join(figures)}: the committed tables equal a fresh run")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
