"""detect() against `graspscope detect` on the reference fixture's sampled input."""
import os
import pathlib

import numpy as np
import pytest

import graspscope
from conftest import REPO, SHARED, cli_error, run_cli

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
    assert str(e.value) == cli_error("detect", reference / "input_points.npy", "--model",
                                     tmp_path / "none.pt", "-o", tmp_path / "b.npz")
    with pytest.raises(graspscope.Error, match="--points must be between"):
        graspscope.detect(np.zeros((2000, 3)), points=10)
