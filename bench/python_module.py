#!/usr/bin/env python3
"""Figures of the Python module (docs/benchmarks.md, "Python module"): import time, render()
against the `graspscope render` process for the same picture, and nms() on 10k grasps.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_module.py [FRAME_DIR] [REPEATS]
"""
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

REPO = pathlib.Path(__file__).resolve().parents[1]
CLI = os.environ.get("GRASPSCOPE_CLI", str(REPO / "build" / "bin" / "graspscope"))


def median_ms(fn, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(1000 * (time.perf_counter() - t))
    return statistics.median(times), min(times)


def main():
    frame = sys.argv[1] if len(sys.argv) > 1 else str(REPO.parent / "shared/data/graspnet-baseline")
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    env = dict(os.environ)
    imports = []
    for _ in range(repeats):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import graspscope"], check=True, env=env)
        imports.append(1000 * (time.perf_counter() - t))
    python_only = median_ms(lambda: subprocess.run([sys.executable, "-c", "pass"], check=True),
                            repeats)[0]
    numpy_only = median_ms(lambda: subprocess.run([sys.executable, "-c", "import numpy"],
                                                  check=True), repeats)[0]
    print("import graspscope (fresh python3 process): median %.0f ms; python3 alone %.0f ms, "
          "python3 -c 'import numpy' %.0f ms" % (statistics.median(imports), python_only,
                                                 numpy_only))

    sys.path.insert(0, str(REPO / "build" / "python"))
    t = time.perf_counter()
    import graspscope
    import numpy as np
    print("import in this process: %.0f ms" % (1000 * (time.perf_counter() - t)))

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "x.png")
        for name, flags, kw in [("rgb, sensor view", [], {}),
                                ("depth + legend", ["--color", "depth"], {"color": "depth"})]:
            cli = median_ms(lambda: subprocess.run([CLI, "-q", "render", frame, "-o", out, *flags],
                                                   check=True), repeats)
            py = median_ms(lambda: graspscope.render(frame, **kw), repeats)
            png = median_ms(lambda: graspscope.render(frame, output=out, **kw), repeats)
            print("render %-17s CLI process %.0f ms (min %.0f) | render() array %.0f ms "
                  "(min %.0f) | render(output=) %.0f ms" % (name, *cli, *py, png[0]))
        pts = graspscope.load_frame(frame).points
        py = median_ms(lambda: graspscope.render(pts, width=1280, height=720), repeats)
        print("render(points array, %d points, orbit 1280x720) %.0f ms (min %.0f)"
              % (len(pts), *py))

    sys.path.insert(0, str(REPO / "tests" / "python"))
    from conftest import random_grasps
    g = random_grasps(10000, seed=1)
    with tempfile.TemporaryDirectory() as tmp:
        np.save(os.path.join(tmp, "g.npy"), g)
        cli = median_ms(lambda: subprocess.run([CLI, "-q", "nms", os.path.join(tmp, "g.npy"), "-o",
                                                os.path.join(tmp, "k.npy")], check=True), repeats)
    py = median_ms(lambda: graspscope.nms(g), repeats)
    print("nms 10k grasps (%d kept): nms() %.1f ms (min %.1f) | CLI process %.0f ms"
          % (len(graspscope.nms(g)), *py, cli[0]))
    print(os.uname().nodename, "load:", open("/proc/loadavg").read().strip())


if __name__ == "__main__":
    main()
