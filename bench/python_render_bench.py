"""render() from Python against the CLI process on the same picture (issue 26).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_render_bench.py [FRAME] [RUNS]

FRAME defaults to ../shared/data/graspnet-baseline. Prints the median and min of RUNS runs
(default 11) of: the CLI as a process (`graspscope -q render FRAME -o x.png`), render() with
output= (the same PNG written) and render() returning the array only, each warm (the first
call of each kind is not counted: it loads the frame's pages into the cache).
"""
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import graspscope

REPO = pathlib.Path(__file__).resolve().parents[1]
FRAME = sys.argv[1] if len(sys.argv) > 1 else str(REPO.parent / "shared/data/graspnet-baseline")
RUNS = int(sys.argv[2]) if len(sys.argv) > 2 else 11
CLI = os.environ.get("GRASPSCOPE_CLI", str(REPO / "build/bin/graspscope"))


def timed(f):
    f()
    times = []
    for _ in range(RUNS):
        t = time.perf_counter()
        f()
        times.append(1000 * (time.perf_counter() - t))
    return statistics.median(times), min(times)


with tempfile.TemporaryDirectory() as tmp:
    png = os.path.join(tmp, "x.png")
    rows = [
        ("CLI process: graspscope -q render FRAME -o x.png",
         lambda: subprocess.run([CLI, "-q", "render", FRAME, "-o", png], check=True)),
        ("render(FRAME, output=x.png)", lambda: graspscope.render(FRAME, png)),
        ("render(FRAME) (array only)", lambda: graspscope.render(FRAME)),
    ]
    frame = graspscope.load_frame(FRAME)
    rows.append(("render(Frame) (loaded once, array only)", lambda: graspscope.render(frame)))
    print("| call | median ms | min ms |\n|---|---|---|")
    for name, f in rows:
        med, low = timed(f)
        print("| %s | %.1f | %.1f |" % (name, med, low))
