"""load_frame and cloud: views of the C++ cloud, the CLI's checks and messages."""
import numpy as np
import pytest

import graspscope
from conftest import cli_error, keyword_error


def test_real_frame_views(real_frame):
    f = graspscope.load_frame(real_frame)
    p = f.points
    assert p.dtype == np.float32 and p.ndim == 2 and p.shape[1] == 3 and len(f) == p.shape[0]
    assert not p.flags.writeable and not p.flags.owndata  # a view into the C++ cloud
    assert f.colors.shape == p.shape and f.colors.dtype == np.uint8
    assert {"depth", "height"} <= set(f.fields)
    assert f.image_size == (1280, 720)
    k = f.intrinsics
    assert k.shape == (3, 3) and k[2, 2] == 1 and k[0, 0] > 0
    # The depth field is each point's z in the camera frame.
    np.testing.assert_allclose(f.fields["depth"], p[:, 2], rtol=1e-6)
    assert f.pixel_index.dtype == np.int32 and f.pixel_index.shape == (len(f),)


def test_views_keep_the_frame_alive(real_frame):
    p = graspscope.load_frame(real_frame).points  # the Frame itself is gone
    assert np.isfinite(p).all() and p.shape[0] > 1000


def test_dataset_frame_with_graspness(dataset):
    f = graspscope.load_frame(dataset, scene=0, frame=1, graspness=True)
    g = f.fields["graspness"]
    assert g.shape == (len(f),) and 0 <= g.min() and g.max() <= 1
    np.testing.assert_array_equal(
        g, graspscope.graspness(dataset, 0, 1)[:, 0].astype(np.float32))


def test_cloud_from_arrays():
    pts = np.random.default_rng(1).uniform(-1, 1, (500, 3))
    c = graspscope.cloud(pts, colors=np.full((500, 3), 200, np.uint8),
                         fields={"noise": np.arange(500.0)})
    np.testing.assert_array_equal(c.points, pts.astype(np.float32))
    np.testing.assert_array_equal(c.fields["noise"], np.arange(500, dtype=np.float32))
    assert "height" in c.fields and c.intrinsics is None


def test_missing_path_message_is_the_clis(tmp_path):
    missing = str(tmp_path / "nothing.npy")
    with pytest.raises(graspscope.Error) as e:
        graspscope.load_frame(missing)
    assert str(e.value) == keyword_error("render", missing, "-o", tmp_path / "x.png")
    assert isinstance(e.value, RuntimeError)


def test_bad_arrays_raise():
    with pytest.raises(graspscope.Error, match=r"point array is \(4, 2\) float64"):
        graspscope.cloud(np.zeros((4, 2)))
    with pytest.raises(graspscope.Error, match="NaN|finite"):
        graspscope.cloud(np.array([[0, 0, np.nan]] * 4))
    assert len(graspscope.cloud(np.array([[0, 0, np.nan], [0, 0, 1.0]]), drop_nan=True)) == 1
    with pytest.raises(graspscope.Error, match="has 3 values but the cloud has 4 points"):
        graspscope.cloud(np.zeros((4, 3)), fields={"f": np.zeros(3)})
    with pytest.raises(graspscope.Error, match=r"point array is \(\) object"):
        graspscope.cloud(object())
