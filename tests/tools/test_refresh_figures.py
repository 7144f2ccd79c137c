#!/usr/bin/env python3
"""tools/refresh_figures.py on a scratch tree: a stale table is found by --check (exit 1) and rewritten by a run,
after which --check passes; a marker without its end, or --cheap with --long, exits 2 and writes nothing; a figure
whose image is missing is skipped (exit 77 under --check).
Usage: test_refresh_figures.py SOURCE_DIR HOST_BUILD_DIR"""
import os
import shutil
import subprocess
import sys
import tempfile

SRC, BUILD = sys.argv[1], sys.argv[2]
STALE = "<!-- figures:table1 begin -->\n| old | table |\n<!-- figures:table1 end -->\n"


def tool(tree, *args):
    cmd = [sys.executable, os.path.join(tree, "tools", "refresh_figures.py"), "--build", BUILD,
           "--cross-root", os.path.join(tree, "no_build"), *args]
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=False)
    return res.returncode, res.stdout


def expect(cond, what, out=""):
    if not cond:
        print(f"FAIL: {what}\n{out}")
        sys.exit(1)
    print(f"ok: {what}")


with tempfile.TemporaryDirectory(prefix="bcu_refresh_test_") as tree:
    os.makedirs(os.path.join(tree, "tools", "gates"))
    shutil.copy(os.path.join(SRC, "tools", "refresh_figures.py"), os.path.join(tree, "tools"))
    shutil.copy(os.path.join(SRC, "tools", "figures_landing.py"), os.path.join(tree, "tools"))
    shutil.copy(os.path.join(SRC, "tools", "figures_fixed.py"), os.path.join(tree, "tools"))
    os.symlink(os.path.join(SRC, "sim_host"), os.path.join(tree, "sim_host"))
    doc = os.path.join(tree, "NOTES.md")
    with open(doc, "w", encoding="utf-8") as f:
        f.write("# notes\n\n" + STALE + "\nafter\n")
    rc, out = tool(tree, "--check", "--only", "table1")
    expect(rc == 1 and "table1 is stale" in out, "--check finds the stale table (exit 1)", out)
    rc, out = tool(tree, "--only", "table1")
    text = open(doc, encoding="utf-8").read()
    expect(rc == 0 and "| e% [%] (eq. 47) | 95.67 |" in text and text.endswith("\nafter\n"),
           "a run rewrites the table between its markers only", out + text)
    rc, out = tool(tree, "--check", "--only", "table1")
    expect(rc == 0, "--check passes on the fresh table", out)
    rc, out = tool(tree, "--check", "--only", "image-sizes")
    expect(rc == 77 and "skipped" in out, "a missing image is skipped (exit 77)", out)
    with open(doc, "a", encoding="utf-8") as f:
        f.write("<!-- figures:table1 begin -->\nno end\n")
    before = open(doc, encoding="utf-8").read()
    rc, out = tool(tree, "--only", "table1")
    expect(rc == 2 and "has no end" in out and open(doc, encoding="utf-8").read() == before,
           "a marker without its end exits 2 and writes nothing", out)
    rc, out = tool(tree, "--cheap", "--long")
    expect(rc == 2, "--cheap with --long is refused (exit 2)", out)
print("refresh_figures: all checks passed")
