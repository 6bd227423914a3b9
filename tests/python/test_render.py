"""render() against `graspscope render` on the same inputs: the same PNG bytes, and the
returned array holds exactly the PNG's pixels."""
import threading
import time

import numpy as np
import pytest

import graspscope
from conftest import cli_error, keyword_error, run_cli


def same_picture(tmp_path, cli_args, py_input, **kw):
    """Renders with the CLI and with render(); asserts identical PNG files and pixels."""
    cli_png, py_png = tmp_path / "cli.png", tmp_path / "py.png"
    run_cli("render", *cli_args, "-o", cli_png)
    image = graspscope.render(py_input, output=py_png, **kw)
    assert py_png.read_bytes() == cli_png.read_bytes()
    expected = graspscope.read_png(str(cli_png))
    assert image.shape == expected.shape and image.dtype == np.uint8
    np.testing.assert_array_equal(image, expected)
    # Without output= the same pixels come back and nothing is written.
    np.testing.assert_array_equal(graspscope.render(py_input, **kw), expected)
    return image


def test_real_frame_sensor_view(tmp_path, real_frame):
    img = same_picture(tmp_path, [real_frame], real_frame)
    assert img.shape == (720, 1280, 3)


def test_colour_field_colormap_range_legend(tmp_path, real_frame):
    same_picture(tmp_path,
                 [real_frame, "--color", "depth", "--colormap", "turbo", "--range", "0.4:1.2",
                  "--no-legend", "--width", "640"],
                 real_frame, color="depth", colormap="turbo", range=(0.4, 1.2), legend=False,
                 width=640)


def test_array_input_matches_npy_file(tmp_path):
    pts = np.random.default_rng(3).uniform(-0.2, 0.2, (4000, 3)).astype(np.float32)
    np.save(tmp_path / "pts.npy", pts)
    same_picture(tmp_path,
                 [tmp_path / "pts.npy", "--view", "orbit", "--azimuth", "40", "--width", "320",
                  "--height", "240", "--background", "white"],
                 pts, view="orbit", azimuth=40, width=320, height=240, background="white")


def test_frame_object_renders_like_its_path(tmp_path, real_frame):
    f = graspscope.load_frame(real_frame)
    same_picture(tmp_path, [real_frame, "--width", "320"], f, width=320)


def test_dataset_grasps_nms_collision_top(tmp_path, dataset, gt_grasps):
    np.save(tmp_path / "g.npy", gt_grasps)
    same_picture(tmp_path,
                 [dataset, "--frame", "0", "--grasps", tmp_path / "g.npy", "--nms", "--collision",
                  "--show-collided", "--top", "20", "--grasp-range", "0:1", "--width", "480"],
                 dataset, frame=0, grasps=gt_grasps, nms=True, collision=True,
                 show_collided=True, top=20, grasp_range=(0, 1), width=480)


def test_ground_truth_graspness_fit_view(tmp_path, dataset):
    same_picture(tmp_path, [dataset, "--frame", "1", "--color", "graspness", "--view", "fit",
                            "--width", "480"],
                 dataset, frame=1, color="graspness", view="fit", width=480)


def test_bad_flags_raise_the_clis_messages(tmp_path, real_frame):
    out = tmp_path / "x.png"
    cases = [
        ({"color": "nope"}, ["--color", "nope"]),
        ({"colormap": "rainbow"}, ["--colormap", "rainbow"]),
        ({"width": -3}, ["--width", "-3"]),
        ({"range": (1, 0)}, ["--range", "1.0:0.0"]),
        ({"view": str(tmp_path / "missing.json")}, ["--view", tmp_path / "missing.json"]),
    ]
    for kw, flags in cases:
        with pytest.raises(graspscope.Error) as e:
            graspscope.render(real_frame, **kw)
        assert str(e.value) == keyword_error("render", real_frame, "-o", out, *flags), kw
    with pytest.raises(graspscope.Error, match="no keyword .no_such_flag."):
        graspscope.render(real_frame, no_such_flag=1)
    with pytest.raises(graspscope.Error, match="a GraspGroup is"):
        graspscope.render(real_frame, grasps=np.zeros((3, 5)))
    with pytest.raises(graspscope.Error, match="sensor needs an RGB-D frame"):
        graspscope.render(np.random.default_rng(0).uniform(0, 1, (100, 3)), view="sensor")


def test_gil_is_released_during_render(real_frame):
    ticks, done = [0], threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    t = threading.Thread(target=count, daemon=True)
    t.start()
    start = time.perf_counter()
    try:
        graspscope.render(real_frame, width=640)
    finally:  # a failing render must not leave the counter running (pytest would never exit)
        elapsed = time.perf_counter() - start
        done.set()
        t.join()
    # A held GIL would leave the counter near zero for the whole render.
    assert ticks[0] > 0.3 * elapsed / 0.0011, (ticks[0], elapsed)
