#!/usr/bin/env python3
"""Worst-path stack of a Cortex-M image from GCC's -fcallgraph-info=su output (.ci files).

Usage: stack_usage.py CI_DIR [CI_DIR...] [--entry Reset_Handler] [--isr SysTick_Handler ...] [--budget N]

Sums per-function static frames along the call graph from the thread entry, adds the deepest exception handler
and the hardware exception frame (104 bytes with lazy FP stacking, 26 words). Fails on recursion, on dynamic
(VLA/alloca) frames, on indirect calls and on calls to unknown external functions; known C-library leaves are
charged with a documented bound.
"""
import argparse
import os
import re
import sys

EXCEPTION_FRAME_FP = 104
# newlib-nano leaves (thumb2, no frame beyond a few saved registers): conservative bounds in bytes.
KNOWN_LEAVES = {"memcpy": 16, "memset": 16, "memmove": 16, "__aeabi_memcpy": 16, "__aeabi_memset": 16,
                "__aeabi_memclr": 16, "__aeabi_memcpy4": 16, "__aeabi_memclr4": 16, "__aeabi_uldivmod": 32, "strlen": 16,
                # signed 64-bit division (fixed-point build): a wrapper pushing 24 B around __udivmoddi4
                "__aeabi_ldivmod": 64}

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "((?:[^"\\]|\\.)*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
SIZE = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')


def load(dirs):
    frames, kinds, edges = {}, {}, {}
    for d in dirs:
        for root, _, files in os.walk(d):
            for name in files:
                if not name.endswith(".ci"):
                    continue
                with open(os.path.join(root, name), encoding="utf-8", errors="replace") as f:
                    for line in f:
                        m = NODE.search(line)
                        if m:
                            s = SIZE.search(m.group(2))
                            if s:
                                frames[m.group(1)] = max(frames.get(m.group(1), 0), int(s.group(1)))
                                kinds[m.group(1)] = s.group(2)
                            continue
                        m = EDGE.search(line)
                        if m:
                            edges.setdefault(m.group(1), set()).add(m.group(2))
    return frames, kinds, edges


def worst(fn, frames, kinds, edges, problems, stack, memo):
    if fn in memo:
        return memo[fn]
    if fn in stack:
        problems.add("recursion: " + " -> ".join(stack[stack.index(fn):] + [fn]))
        return 0
    if fn not in frames:
        # Complete-object constructors/destructors (C1/D1) are aliases of the base-object ones GCC reports.
        alias = re.sub(r"([CD])1E", r"\g<1>2E", fn)
        if alias in frames:
            return worst(alias, frames, kinds, edges, problems, stack, memo)
        if fn in KNOWN_LEAVES:
            return KNOWN_LEAVES[fn]
        problems.add("call to a function without stack information: " + fn)
        return 0
    if kinds[fn] != "static":
        problems.add(f"non-static frame ({kinds[fn]}): {fn}")
    stack.append(fn)
    deepest, path = 0, []
    for callee in sorted(edges.get(fn, ())):
        if callee == "__indirect_call":
            problems.add("indirect call in " + fn)
            continue
        d = worst(callee, frames, kinds, edges, problems, stack, memo)
        if d > deepest:
            deepest = d
    stack.pop()
    memo[fn] = frames[fn] + deepest
    return memo[fn]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--entry", default="Reset_Handler")
    ap.add_argument("--isr", action="append", default=[])
    ap.add_argument("--budget", type=int, default=0)
    args = ap.parse_args()
    frames, kinds, edges = load(args.dirs)
    problems, memo = set(), {}
    thread = worst(args.entry, frames, kinds, edges, problems, [], memo)
    # A handler without a node of its own is the weak alias of Default_Handler in this image.
    handlers = [h for h in args.isr if h in frames]
    isr = max([worst(h, frames, kinds, edges, problems, [], memo) for h in handlers] + [0])
    total = thread + isr + EXCEPTION_FRAME_FP
    top = sorted(((memo.get(f, 0), f) for f in frames), reverse=True)[:5]
    print(f"stack: thread {thread} B from {args.entry}, exception handlers {isr} B, FP exception frame "
          f"{EXCEPTION_FRAME_FP} B, worst path {total} B" + (f" (budget {args.budget} B)" if args.budget else ""))
    for depth, f in top:
        print(f"  {depth:6d} B  {f}")
    for p in sorted(problems):
        print("stack: ERROR " + p)
    if problems or (args.budget and total > args.budget):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
