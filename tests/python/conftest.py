"""Fixtures of the Python module's tests: the CLI they are compared with, the real GraspNet
frame (../shared), and one small synthetic dataset made by `graspscope synth`.

CTest runs them with PYTHONPATH=build/python, GRASPSCOPE_CLI and GRASPSCOPE_TEST_OUTPUT_DIR.
"""
import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

import graspscope

REPO = pathlib.Path(__file__).resolve().parents[2]
CLI = os.environ.get("GRASPSCOPE_CLI", str(REPO / "build" / "bin" / "graspscope"))
SHARED = pathlib.Path(os.environ.get("GRASPSCOPE_SHARED_DIR", str(REPO.parent / "shared")))
OUTPUT = pathlib.Path(os.environ.get("GRASPSCOPE_TEST_OUTPUT_DIR",
                                     str(REPO / "build" / "test-output")))


def run_cli(*args, ok=True):
    """Runs build/bin/graspscope; returns the CompletedProcess (checked when ok)."""
    r = subprocess.run([CLI, "-q", *map(str, args)], capture_output=True, text=True)
    if ok and r.returncode != 0:
        raise AssertionError("graspscope %s failed (%d): %s" % (args, r.returncode, r.stderr))
    return r


def cli_error(*args):
    """The message the CLI prints for a failing command, without 'graspscope: error: '."""
    r = run_cli(*args, ok=False)
    assert r.returncode == 1, r.stderr
    line = [l for l in r.stderr.splitlines() if l.startswith("graspscope: error: ")][-1]
    return line[len("graspscope: error: "):]


def keyword_error(*args):
    """The CLI's message as Python gives it: each --flag-name written as the keyword flag_name=."""
    return re.sub(r"--([a-z][a-z0-9]*(?:-[a-z0-9]+)*)",
                  lambda m: m.group(1).replace("-", "_") + "=", cli_error(*args))


@pytest.fixture(scope="session")
def real_frame():
    d = SHARED / "data" / "graspnet-baseline"
    if not (d / "depth.png").exists():
        pytest.skip("the real GraspNet frame (../shared/data/graspnet-baseline) is missing")
    return str(d)


@pytest.fixture(scope="session")
def dataset():
    """One scene, two kinect frames, three objects: made once per build folder."""
    done = OUTPUT / "python_dataset" / "ds"
    if not (done / "splits.json").exists():
        base = done.parent
        base.mkdir(parents=True, exist_ok=True)
        mine = base / ("ds.building.%d" % os.getpid())
        run_cli("synth", "--out", mine, "--scenes", "1", "--frames", "2", "--objects", "3:3",
                "--models", "4", "--label-spacing", "0.02", "--camera", "kinect", "--seed", "7")
        try:
            mine.rename(done)
        except OSError:  # another process got there first: use theirs
            pass
    return str(done)


@pytest.fixture(scope="session")
def gt_grasps(dataset):
    """Ground-truth grasps of frame 0, the CLI's own."""
    return graspscope.labels_to_grasps(dataset, scene=0, frame=0)


def random_grasps(n, seed=0):
    """n valid GraspGroup rows (float32) spread over a 30 cm cube, scores in (0, 1]."""
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    r = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
                  2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                  2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], axis=1)
    g = np.zeros((n, 17), np.float64)
    g[:, 0] = rng.uniform(0.01, 1, n).round(2)  # ties on purpose: NMS order must match
    g[:, 1] = rng.uniform(0.01, 0.1, n)
    g[:, 2] = 0.02
    g[:, 3] = 0.02
    g[:, 4:13] = r
    g[:, 13:16] = rng.uniform(-0.15, 0.15, (n, 3)) + [0, 0, 0.6]
    g[:, 16] = -1
    return g.astype(np.float32)
