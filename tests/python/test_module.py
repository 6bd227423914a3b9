"""The package's contract with Python callers: signatures, version, paths, keywords in
messages, float colours, pickling, and threads."""
import inspect
import os
import pathlib
import pickle
import subprocess
import sys

import numpy as np
import pytest

import graspscope
from conftest import CLI, run_cli


def test_every_function_has_a_signature_and_a_docstring():
    for name in graspscope.__all__:
        obj = getattr(graspscope, name)
        if not callable(obj) or isinstance(obj, type):
            continue
        inspect.signature(obj)  # raises for a bare pybind11 builtin
        assert obj.__doc__ and len(obj.__doc__) > 40, name
        assert obj.__module__ == "graspscope", name
    stubs = pathlib.Path(graspscope.__file__).with_name("__init__.pyi")
    assert stubs.exists() and stubs.with_name("py.typed").exists()
    for name in graspscope.__all__:
        if name != "__version__":
            assert ("def %s(" % name in stubs.read_text() or "class %s" % name
                    in stubs.read_text()), name


def test_version_is_the_clis():
    out = subprocess.run([CLI, "--version"], capture_output=True, text=True).stdout
    assert out.split()[1] == graspscope.__version__


def test_paths_may_be_pathlib(tmp_path, dataset, real_frame):
    root, real = pathlib.Path(dataset), pathlib.Path(real_frame)
    f = graspscope.load_frame(root, frame=0)
    assert len(f) > 0
    g = graspscope.labels_to_grasps(root, frame=0)
    assert graspscope.graspness(root, frame=0).shape[1] == 1
    assert graspscope.collide(root, g[:5], frame=0)["collides"].shape == (5,)
    image = graspscope.render(real, tmp_path / "a.png", width=64, height=48)
    np.testing.assert_array_equal(graspscope.read_png(tmp_path / "a.png")[..., :3], image)
    graspscope.write_png(tmp_path / "b.png", image)
    r = graspscope.evaluate(root, {0: g[::20]}, scene=0, frames=[0])
    assert r["dump"] is None  # the in-memory dump's folder is gone once evaluate returns
    with pytest.raises(graspscope.Error, match=r"path= must be a path \(str or pathlib.Path\)"):
        graspscope.load_frame(3)


def test_messages_name_keywords_not_flags(dataset):
    with pytest.raises(graspscope.Error) as e:
        graspscope.collide(dataset, np.zeros((0, 17)), voxel=0)
    assert str(e.value).startswith("voxel= must be > 0") and "--" not in str(e.value)
    with pytest.raises(graspscope.Error, match=r"no keyword 'colour' \(did you mean color=\?\)"):
        graspscope.render(dataset, colour="label")
    with pytest.raises(graspscope.Error, match=r"verdicts= takes a path, not ndarray"):
        graspscope.render(dataset, verdicts=np.zeros((3, 4)))
    with pytest.raises(graspscope.Error, match="the dump dict is empty"):
        graspscope.evaluate(dataset, {}, scene=0)
    with pytest.raises(graspscope.Error, match="threads= must be a whole number"):
        graspscope.nms(np.zeros((0, 17)), threads=0)



def test_render_keywords_fill_a_typed_request(dataset, real_frame):
    """render()'s keywords are the display-settings table plus the request's fields: no flag
    parser in between, so a message names the keyword and its value as the caller wrote it."""
    cases = [({"point_size": -1}, "point_size= must be a diameter in pixels in (0, 256]"),
             ({"top": -1}, "top= must be a whole number >= 0, not '-1'"),
             ({"top": True}, "top= takes a number or a string, not True"),
             ({"nms": "yes"}, "nms= takes True or False, not 'yes'"),
             ({"width": "wide"}, "width= must be a whole number, not 'wide'"),
             ({"zoom": 0}, "zoom= must be a positive distance scale"),
             ({"voxel": 0}, "voxel= must be > 0"),
             ({"grasp_color": "nope"}, "grasp_color= must be score, friction, verdict or transition"),
             ({"range": (1, 0)}, "range= expects MIN:MAX with MIN < MAX"),
             ({"background": (300, 0, 0)}, "background= expects R,G,B (0-255)")]
    for kw, start in cases:
        with pytest.raises(graspscope.Error) as e:
            graspscope.render(real_frame, **kw)
        assert str(e.value).startswith(start), (kw, str(e.value))
        assert "--" not in str(e.value), str(e.value)
    # numpy scalars are numbers; every row of the table is a keyword and is listed.
    image = graspscope.render(real_frame, width=np.int64(64), point_size=np.float32(2.0))
    assert image.shape == (36, 64, 3)
    # Strings for numbers (as argparse gives them) and the CLI's --no-X switches as no_X=True.
    np.testing.assert_array_equal(
        graspscope.render(real_frame, width="64", no_legend=True),
        graspscope.render(real_frame, width=64, legend=False))
    with pytest.raises(graspscope.Error, match=r"did you mean fields=\?"):
        graspscope.render(real_frame, field={"a": "b.npy"})
    listed = graspscope.render_flags()
    for key in ("color", "point_size", "hide_background", "grasp_colormap", "verdict_filter",
                "per_object", "width", "zoom", "landscape"):
        assert "  " + key + "=" in listed, key


def test_nms_thresholds_are_keywords_in_degrees():
    g = np.zeros((0, 17))
    with pytest.raises(TypeError):
        graspscope.nms(g, 0.03, 30)  # graspnetAPI's nms(0.03, 30 / 180 * pi) takes radians
    assert "rotation_deg" in inspect.signature(graspscope.nms).parameters


def test_float_colours_and_images_are_scaled_not_truncated(tmp_path):
    rng = np.random.default_rng(0)
    pts = rng.uniform(0, 1, (50, 3))
    colors = rng.uniform(0, 1, (50, 3))  # Open3D's np.asarray(pcd.colors)
    c = graspscope.cloud(pts, colors=colors)
    np.testing.assert_array_equal(c.colors, np.rint(colors * 255).astype(np.uint8))
    assert c.colors.max() > 200
    for bad in (colors * 2, colors - 0.5):
        with pytest.raises(graspscope.Error, match=r"must lie in \[0, 1\]"):
            graspscope.cloud(pts, colors=bad)
    image = rng.uniform(0, 1, (8, 9, 3))
    graspscope.write_png(tmp_path / "f.png", image)
    back = graspscope.read_png(tmp_path / "f.png")
    np.testing.assert_array_equal(back[..., :3], np.rint(image * 255).astype(np.uint8))
    with pytest.raises(graspscope.Error, match=r"must lie in \[0, 1\]"):
        graspscope.write_png(tmp_path / "g.png", image * 3)
    assert not (tmp_path / "g.png").exists()


def test_frames_pickle(dataset):
    frames = [graspscope.load_frame(dataset, frame=1, graspness=True),
              graspscope.load_frame(dataset, fields={"k": np.arange(
                  len(graspscope.load_frame(dataset)), dtype=np.float32)}),
              graspscope.cloud(np.random.default_rng(1).uniform(0, 1, (40, 3)),
                               colors=np.full((40, 3), 7, np.uint8),
                               fields={"w": np.arange(40.0)}, name="mine")]
    for f in frames:
        g = pickle.loads(pickle.dumps(f))
        assert g.source == f.source and len(g) == len(f)
        np.testing.assert_array_equal(g.points, f.points)
        assert (g.colors is None) == (f.colors is None)
        if f.colors is not None:
            np.testing.assert_array_equal(g.colors, f.colors)
        assert set(g.fields) == set(f.fields)
        for k in f.fields:
            np.testing.assert_array_equal(g.fields[k], f.fields[k], err_msg=k)
        assert (g.intrinsics is None) == (f.intrinsics is None)


def test_threads_follow_the_affinity_mask(dataset):
    if not hasattr(os, "sched_setaffinity"):
        pytest.skip("no sched_setaffinity")
    code = ("import os, graspscope; os.sched_setaffinity(0, {min(os.sched_getaffinity(0))}); "
            "print(graspscope._c._available_cpus())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=dict(os.environ))
    assert out.stdout.split() == ["1"], out.stderr
    assert graspscope._c._available_cpus() == len(os.sched_getaffinity(0))
    # The CLI's --threads, before or after the verb, and its check.
    run_cli("--threads", "1", "info", dataset)
    run_cli("info", dataset, "--threads", "1")
    r = run_cli("info", dataset, "--threads", "0", ok=False)
    assert r.returncode == 1 and "--threads" in r.stderr


def test_views_bundles_and_dumps_pass_as_values_without_files(tmp_path, monkeypatch, dataset):
    import tempfile
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    monkeypatch.setenv("TMPDIR", str(scratch))
    # A view dict draws what the same view file draws.
    run_cli("render", dataset, "--view", "fit", "--width", "160", "--height", "120", "-o",
            tmp_path / "v.png", "--save-view", tmp_path / "v.json")
    import json
    view = json.loads((tmp_path / "v.json").read_text())
    by_dict = graspscope.render(dataset, view=view, width=160, height=120)
    by_file = graspscope.render(dataset, view=tmp_path / "v.json", width=160, height=120)
    np.testing.assert_array_equal(by_dict, by_file)
    # A bundle dict (detect()'s end_points) draws what its .npz draws.
    frame = graspscope.load_frame(dataset, graspness=True)
    pts = np.array(frame.points)[:3000]
    bundle = {"point_clouds": pts[None].astype(np.float32),
              "graspness_score": np.linspace(0, 1, len(pts), dtype=np.float32)[None]}
    np.savez(tmp_path / "b.npz", **bundle)
    a = graspscope.render(dataset, bundle=bundle, color="graspness_pred", width=160, height=120)
    b = graspscope.render(dataset, bundle=tmp_path / "b.npz", color="graspness_pred", width=160,
                          height=120)
    np.testing.assert_array_equal(a, b)
    # A dict dump scores what the same dump folder scores.
    g = graspscope.labels_to_grasps(dataset, frame=0)[::10]
    folder = tmp_path / "dump" / "scene_0000" / "kinect"
    folder.mkdir(parents=True)
    np.save(folder / "0000.npy", g)
    from_dict = graspscope.evaluate(dataset, {0: g}, scene=0, frames=[0])
    from_folder = graspscope.evaluate(dataset, tmp_path / "dump", scenes=[0], frames=[0])
    assert from_dict["overall"] == from_folder["overall"]
    np.testing.assert_array_equal(from_dict["verdicts"][(0, 0)],
                                  from_folder["verdicts"][(0, 0)])
    with pytest.raises(graspscope.Error, match=r"lacks 1 of the 2 frames .*dump\[\(0, 1\)\]"):
        graspscope.evaluate(dataset, {0: g}, scene=0, frames=[0, 1])
    assert list(scratch.iterdir()) == []  # nothing went through a temporary file
