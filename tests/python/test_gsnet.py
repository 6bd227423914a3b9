"""detect() against `graspscope detect` on the reference fixture's sampled input."""
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import graspscope
from conftest import REPO, SHARED, cli_error, keyword_error, run_cli

FIXTURE = SHARED / "data" / "fixtures" / "gsnet_reference"
PLUGIN = pathlib.Path(os.environ.get("GRASPSCOPE_BUILD_DIR", str(REPO / "build"))) / "lib" / \
    "libgraspscope_gsnet_net.so"


@pytest.fixture(scope="module")
def reference():
    if not (FIXTURE / "gsnet_reference.tar").exists():
        pytest.skip("the GSNet reference fixture is missing")
    if not PLUGIN.exists():
        pytest.skip("the GSNet plugin was not built (no LibTorch)")
    return FIXTURE


def test_detect_end_points_match_the_clis_bundle(tmp_path, reference):
    pts = str(reference / "input_points.npy")
    tar = str(reference / "gsnet_reference.tar")
    run_cli("detect", pts, "--model", tar, "--as-sampled", "-o", tmp_path / "b.npz")
    d = graspscope.detect(np.load(pts), model=tar, as_sampled=True)
    b = np.load(tmp_path / "b.npz")
    assert set(b.files) == set(d) - {"info"}
    for k in b.files:
        assert d[k].dtype == b[k].dtype and d[k].shape == b[k].shape, k
        np.testing.assert_array_equal(d[k], b[k], err_msg=k)
    assert d["info"]["format"] == "graspness_implementation"
    # GSNet's own shapes: those of the reference's end_points.
    ref = np.load(reference / "expected_end_points.npz")
    for k in ("point_clouds", "objectness_score", "graspness_score", "xyz_graspable",
              "view_score", "grasp_score_pred"):
        assert d[k].shape == ref[k].shape, k


def test_detect_bad_inputs(tmp_path, reference):
    with pytest.raises(graspscope.Error) as e:
        graspscope.detect(np.zeros((2000, 3)), model=str(tmp_path / "none.pt"))
    assert str(e.value) == keyword_error("detect", reference / "input_points.npy", "--model",
                                     tmp_path / "none.pt", "-o", tmp_path / "b.npz")
    with pytest.raises(graspscope.Error, match="points= must be between"):
        graspscope.detect(np.zeros((2000, 3)), points=10)


@pytest.fixture(scope="module")
def plugin():
    if not PLUGIN.exists():
        pytest.skip("the GSNet plugin was not built (no LibTorch)")


def test_detect_without_a_graspable_point_gives_empty_arrays(plugin):
    flat = np.zeros((3000, 3), np.float32)
    flat[:, 0] = np.linspace(-1, 1, 3000)
    flat[:, 2] = 3.0  # a thin line 3 m away: nothing to grasp
    d = graspscope.detect(flat, points=2048)
    assert d["info"]["graspable"] == 0
    shapes = {"xyz_graspable": (1, 0, 3), "view_score": (1, 0, 300),
              "grasp_top_view_inds": (1, 0), "grasp_score_pred": (1, 0, 12, 4),
              "grasp_width_pred": (1, 0, 12, 4), "grasps": (0, 17)}
    for k, shape in shapes.items():
        assert d[k].shape == shape, k
    assert d["point_clouds"].shape == (1, 2048, 3)


def test_detect_file_has_the_keys_of_the_dict_when_nothing_is_graspable(plugin, tmp_path):
    flat = np.zeros((3000, 3), np.float32)
    flat[:, 0] = np.linspace(-1, 1, 3000)
    flat[:, 2] = 3.0
    np.save(tmp_path / "flat.npy", flat)
    run_cli("detect", tmp_path / "flat.npy", "--points", "2048", "-o", tmp_path / "b.npz")
    d = graspscope.detect(flat, points=2048)
    with np.load(tmp_path / "b.npz") as f:
        assert sorted(f.files) == sorted(k for k in d if k != "info")
        for k in f.files:
            assert f[k].shape == d[k].shape, k
    # and the file reads back as a bundle: the picture of a frame with nothing to grasp
    assert graspscope.render(tmp_path / "b.npz", width=64).shape[1] == 64


def _torch_and_blas_threads():
    """The process's LibTorch and OpenBLAS thread counts (what a PyTorch user would see)."""
    import ctypes
    maps = open("/proc/self/maps").read()
    torch_lib = next(l.split()[-1] for l in maps.splitlines() if "libtorch_cpu" in l)
    blas_lib = next((l.split()[-1] for l in maps.splitlines() if "openblas" in l
                     or "libblas" in l), None)
    t = ctypes.CDLL(torch_lib)
    get, put = t._ZN2at15get_num_threadsEv, t._ZN2at15set_num_threadsEi
    get.restype = ctypes.c_int
    blas = ctypes.CDLL(blas_lib) if blas_lib else None
    blas_get = getattr(blas, "openblas_get_num_threads", None) if blas else None
    blas_put = getattr(blas, "openblas_set_num_threads", None) if blas else None
    return get, put, blas_get, blas_put


def test_detect_puts_the_callers_thread_counts_back(plugin, real_frame):
    graspscope.detect(real_frame, points=2048)  # loads LibTorch
    get, put, blas_get, blas_put = _torch_and_blas_threads()
    put(3)
    if blas_put:
        blas_put(2)
    graspscope.detect(real_frame, points=2048, threads=1)
    assert get() == 3
    if blas_get:
        assert blas_get() == 2
    graspscope.detect(real_frame, points=2048)
    assert get() == 3


FORKED = """
import multiprocessing as mp, sys, graspscope
REAL = sys.argv[1]
def work(i):
    return graspscope.detect(REAL, points=2048)["grasps"].shape[1]
graspscope.detect(REAL, points=2048)  # the parent runs GSNet first, as a notebook would
with mp.get_context("fork").Pool(2) as pool:
    print(pool.map_async(work, [0, 1]).get(timeout=240))
"""


@pytest.mark.parametrize("omp", [None, "1"])
def test_detect_works_in_a_forked_pool_after_the_parent_ran_it(plugin, real_frame, omp):
    env = dict(os.environ)
    if omp:
        env["OMP_NUM_THREADS"] = omp
    r = subprocess.run([sys.executable, "-c", FORKED, str(real_frame)], env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.strip() == "[17, 17]"
