#!/usr/bin/env python3
"""tools/loss_by_phase.py on a fresh dry-RTO trace: its e% is the run's eq. 47 figure (summary.json) and the phases
add up to the loss; a restricted span counts less braking; bad input is an error with file:line, exit 2."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOL = os.path.join(ROOT, "tools", "loss_by_phase.py")
BCU_SIM = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(ROOT, "build", "host", "sim_host", "bcu_sim")


def run(*args):
    p = subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True, check=False)
    return p.returncode, p.stdout, p.stderr


def figures(out):
    f = out.split()
    return {"e": float(f[1]), "onset": float(f[4]), "probe": float(f[6]), "rest": float(f[8])}


class LossByPhase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        out = os.path.join(cls.tmp.name, "run")
        subprocess.run([BCU_SIM, os.path.join(ROOT, "sim_host", "scenarios", "rto_dry.ini"), "--out", out,
                        "--no-plots"], check=True, capture_output=True)
        cls.trace = os.path.join(out, "trace.csv")
        with open(os.path.join(out, "summary.json")) as f:
            cls.summary = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_phases_add_up_to_the_runs_eq47_loss(self):
        rc, out, err = run(self.trace)
        self.assertEqual(rc, 0, err)
        g = figures(out)
        self.assertAlmostEqual(g["e"], self.summary["efficiency_pct"], delta=0.05)
        self.assertAlmostEqual(g["onset"] + g["probe"] + g["rest"], 100.0 - g["e"], delta=0.02)
        self.assertGreater(g["onset"], 0.0)   # the brake application is never free

    def test_a_first_strip_counts_only_its_own_braking(self):
        rc, out, err = run(self.trace, "--until-m", "100")
        self.assertEqual(rc, 0, err)
        whole = figures(run(self.trace)[1])
        self.assertGreater(figures(out)["onset"], whole["onset"])   # the onset weighs more in a short span

    def test_bad_input_is_an_error_with_the_place(self):
        bad = os.path.join(self.tmp.name, "bad.csv")
        with open(bad, "w") as f:
            f.write("a,b\n1,2\n")
        rc, out, err = run(bad)
        self.assertEqual((rc, out), (2, ""))
        self.assertIn("bad.csv:1:", err)
        rc, out, err = run(self.trace, "--until-m", "x")
        self.assertEqual((rc, out), (2, ""))
        self.assertIn("--until-m", err)


if __name__ == "__main__":
    unittest.main()
