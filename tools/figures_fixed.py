"""The fixed-point build beside the float one, for tools/refresh_figures.py (figure `fixed`, a long one).

Table 1 on both host builds (bcu_sim, summary.json), the envelope campaign on both with its run-by-run parity
(tools/fixed_parity.py), the Cortex-M3 PIL tick (tools/m3_pil_smoke.sh) and the M3 flight image's size
(tools/gates/check_image.sh with the board's budgets).
"""
import json
import os
import re
import subprocess
import sys

TABLE1 = [("dry", "rto_dry"), ("dry -> very wet", "rto_dry_to_very_wet")]


def _summary(run, build, name, out):
    run([os.path.join(build, "sim_host", "bcu_sim"), f"sim_host/scenarios/{name}.ini", "--no-plots", "--no-trace",
         "--out", out])
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def _campaign(out):
    with open(os.path.join(out, "campaign.json"), encoding="utf-8") as f:
        c = json.load(f)
    e, r = c["efficiency_pct"], c["distance_ratio"]
    return f"{e['p1']:.2f} / {e['median']:.2f}, {r['p99']:.4f}, {c['locks_over_0_1s']}"


def _grab(pattern, text, what):
    m = re.search(pattern, text)
    if m is None:
        raise RuntimeError(f"no {what} in:\n{text}")
    return m.groups()


def fixed_rows(root, host, cross_root, jobs, tmp, run):
    """[(label, float cell, fixed cell)] and the commands they came from; FileNotFoundError when a build is missing."""
    host_fixed = os.path.join(os.path.dirname(os.path.abspath(host)), "host-fixed")
    m3_root = os.path.join(cross_root, "cortex-m3")
    for need, preset in ((os.path.join(host_fixed, "sim_host", "bcu_sim"), "host-fixed"),
                         (os.path.join(m3_root, "hal", "cortex_m", "bcu_pil_an385.elf"), "cortex-m3")):
        if not os.path.exists(need):
            raise FileNotFoundError(f"{need} not built (cmake --preset {preset} && cmake --build --preset {preset})")
    rows = []
    for label, name in TABLE1:
        f = _summary(run, host, name, os.path.join(tmp, "float-" + name))
        x = _summary(run, host_fixed, name, os.path.join(tmp, "fixed-" + name))
        rows.append((f"Table 1 {label}: e% / distance ratio", f"{f['efficiency_pct']:.2f} % / {f['distance_ratio']:.4f}",
                     f"{x['efficiency_pct']:.2f} % / {x['distance_ratio']:.4f} ({x.get('saturations', 0)} saturations)"))
    par = os.path.join(tmp, "parity")
    text = run([sys.executable, os.path.join(root, "tools/fixed_parity.py"), "--run", "sim_host/campaigns/envelope.ini",
                "--out", par, "--jobs", str(jobs)])
    de = _grab(r"\|delta e%\|\s+p50 \S+\s+p99 (\S+)\s+max (\S+)", text, "e% parity line")
    dd = _grab(r"\|delta distance\|\s+p50 \S+\s+p99 (\S+)\s+max (\S+)", text, "distance parity line")
    sat = _grab(r"fixed-build runs with saturations: (\d+)", text, "saturation line")[0]
    rows.append(("Envelope (2000 runs): e% p1 / median, ratio p99, locks > 0.1 s", _campaign(os.path.join(par, "float")),
                 _campaign(os.path.join(par, "fixed")) + f", {sat} runs with a saturation"))
    rows.append(("Envelope run by run: abs(delta e%) p99 / max [point], abs(delta distance) p99 [%]", "-",
                 f"{de[0]} / {de[1]}, {dd[0]}"))
    smoke = run(["sh", os.path.join(root, "tools/m3_pil_smoke.sh")])
    tick = _grab(r"instructions per tick: max (\d+) .*, mean ([0-9.]+)", smoke, "M3 tick line")
    share = _grab(r"worst tick uses ([0-9.]+) %", smoke, "M3 budget line")[0]
    rows.append(("Cortex-M3 PIL tick, dry RTO: worst / mean [instructions], worst against 7 ms at 25 MHz", "-",
                 f"{tick[0]} / {tick[1]}, {share} %"))
    elf = os.path.join(m3_root, "hal", "cortex_m", "bcu_rt_an385.elf")
    env = dict(os.environ, BCU_GATE_BUDGETS=os.path.join(root, "tools/gates/budgets_an385.txt"))
    res = subprocess.run(["sh", os.path.join(root, "tools/gates/check_image.sh"), elf], cwd=root, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=False)
    size = _grab(r": flash (\d+) B \(budget \d+\), RAM (\d+) B", res.stdout, "M3 image size line")
    rows.append(("Cortex-M3 flight image: flash / RAM [B]", "-", f"{size[0]} / {size[1]}"))
    commands = ["build/{host,host-fixed}/sim_host/bcu_sim sim_host/scenarios/rto_dry{,_to_very_wet}.ini --out DIR",
                "python3 tools/fixed_parity.py --run sim_host/campaigns/envelope.ini --out DIR",
                "sh tools/m3_pil_smoke.sh",
                "BCU_GATE_BUDGETS=tools/gates/budgets_an385.txt tools/gates/check_image.sh "
                "build/cortex-m3/hal/cortex_m/bcu_rt_an385.elf"]
    return rows, commands
