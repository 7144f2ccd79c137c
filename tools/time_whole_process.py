#!/usr/bin/env python3
"""Wall time of whole bcu_sim processes (start to exit, trace and summary written), builds side by side.

  python3 tools/time_whole_process.py [--runs N] BCU_SIM [BCU_SIM ...] -- SCENARIO.ini [bcu_sim options]

Each pass runs every build once, in the order given (so that a change of machine load falls on all of them),
each with its own --out folder under a temporary one; a run is spawned with an argument vector (os.posix_spawn,
stdout to /dev/null) and timed with time.perf_counter from the spawn to the reaped exit. Prints, per build, the
shortest and the median wall time and the multiple of real time (the run's simulated seconds, sim_time_s of its
summary.json, over the wall time), and the load averages (uptime) before and after. A program that writes no
summary.json (/bin/true: what a spawn and exit cost) gets its times alone. Exit 2 on a bad command line, 1 when a
run fails.
"""
import json
import os
import statistics
import sys
import tempfile
import time


def usage(message):
    print("time_whole_process.py: " + message, file=sys.stderr)
    print(__doc__.strip().splitlines()[2], file=sys.stderr)
    sys.exit(2)


def parse(argv):
    runs = 15
    if "--" not in argv:
        usage("expected '--' before the scenario and its options")
    cut = argv.index("--")
    head, args = argv[:cut], argv[cut + 1:]
    builds = []
    i = 0
    while i < len(head):
        if head[i] == "--runs":
            if i + 1 >= len(head) or not head[i + 1].isdigit() or int(head[i + 1]) < 1:
                usage("--runs needs a whole number of at least 1")
            runs = int(head[i + 1])
            i += 2
            continue
        builds.append(head[i])
        i += 1
    if not builds or not args:
        usage("expected at least one bcu_sim build and a scenario")
    for b in builds:
        if not os.access(b, os.X_OK):
            usage(b + " is not an executable file")
    return runs, builds, args


def load():
    with open("/proc/loadavg", encoding="ascii") as f:
        return " ".join(f.read().split()[:3])


def run_once(build, args, out_dir, devnull):
    argv = [build] + args + ["--out", out_dir]
    t0 = time.perf_counter()
    pid = os.posix_spawn(build, argv, os.environ, file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1)])
    _, status = os.waitpid(pid, 0)
    wall_s = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        print("time_whole_process.py: %s exited with %d" % (" ".join(argv), os.waitstatus_to_exitcode(status)),
              file=sys.stderr)
        sys.exit(1)
    return wall_s


def main():
    runs, builds, args = parse(sys.argv[1:])
    walls = {b: [] for b in builds}
    sim_s = {}
    before = load()
    devnull = os.open(os.devnull, os.O_WRONLY)
    with tempfile.TemporaryDirectory(prefix="bcu_time_") as tmp:
        for _ in range(runs):
            for k, b in enumerate(builds):
                out_dir = os.path.join(tmp, str(k))
                walls[b].append(run_once(b, args, out_dir, devnull))
                summary = os.path.join(out_dir, "summary.json")
                if b not in sim_s and os.path.exists(summary):
                    with open(summary, encoding="utf-8") as f:
                        sim_s[b] = json.load(f)["sim_time_s"]
    after = load()
    print("%d runs each, alternated; load averages before %s, after %s" % (runs, before, after))
    for b in builds:
        best, median = min(walls[b]), statistics.median(walls[b])
        if b in sim_s:
            print("%s: shortest %.2f ms (%.0fx), median %.2f ms (%.0fx), %.3f s simulated"
                  % (b, best * 1e3, sim_s[b] / best, median * 1e3, sim_s[b] / median, sim_s[b]))
        else:   # not a bcu_sim (no summary.json): the spawn and exit alone, e.g. /bin/true
            print("%s: shortest %.2f ms, median %.2f ms" % (b, best * 1e3, median * 1e3))
    return 0


if __name__ == "__main__":
    sys.exit(main())
