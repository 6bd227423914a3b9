"""graspness and evaluate against `graspscope graspness` and `graspscope eval`."""
import json
import pathlib

import numpy as np
import pytest

import graspscope
from conftest import cli_error, keyword_error, run_cli


def test_graspness_matches_the_written_file(dataset):
    run_cli("graspness", dataset, "--scenes", "0", "--frames", "0")
    written = np.load(f"{dataset}/graspness/scene_0000/kinect/0000.npy")
    g = graspscope.graspness(dataset, scene=0, frame=0)
    assert g.shape == written.shape and g.dtype == written.dtype
    np.testing.assert_array_equal(g, written)
    assert g.shape[0] == len(graspscope.load_frame(dataset, frame=0, graspness=True))


def test_graspness_bad_parameters(tmp_path, dataset):
    for kw, flags in [({"friction": 0}, ["--friction", "0"]),
                      ({"measure": "median"}, ["--measure", "median"]),
                      ({"camera": "zed"}, ["--camera", "zed"])]:
        with pytest.raises(graspscope.Error) as e:
            graspscope.graspness(dataset, **kw)
        assert str(e.value) == keyword_error("graspness", dataset, *flags)


def test_evaluate_matches_the_cli(tmp_path, dataset):
    dump = {f: graspscope.labels_to_grasps(dataset, frame=f)[::5] for f in (0, 1)}
    for f, g in dump.items():
        d = tmp_path / "dump" / "scene_0000" / "kinect"
        d.mkdir(parents=True, exist_ok=True)
        np.save(d / ("%04d.npy" % f), g)
    run_cli("eval", dataset, "--dump", tmp_path / "dump", "-o", tmp_path / "res.json")
    cli = json.loads((tmp_path / "res.json").read_text())
    for result in (graspscope.evaluate(dataset, dump, scene=0),
                   graspscope.evaluate(dataset, str(tmp_path / "dump"))):
        acc, verdicts = result.pop("accuracy"), result.pop("verdicts")
        result.pop("dump"), cli.pop("dump", None)
        assert result == {k: v for k, v in cli.items()}
        np.testing.assert_array_equal(acc, np.load(tmp_path / "res_accuracy.npy"))
        for f in (0, 1):
            np.testing.assert_array_equal(
                verdicts[(0, f)],
                np.load(tmp_path / "res_verdicts" / "scene_0000" / "kinect" / ("%04d.npy" % f)))
    assert result["overall"]["ap"] > 0


def test_evaluate_splits_the_ap_by_cause(dataset):
    """earned + lost = 1 per frame and friction; earned is the AP; the run's decomposition is
    the mean of its scenes' and the objects' shares add up with the unfilled ranks."""
    rng = np.random.default_rng(1)
    dump = {}
    for f in (0, 1):
        g = graspscope.labels_to_grasps(dataset, frame=f)[::7].copy()
        g[:, 13:16] += rng.normal(0, 0.006, (len(g), 3))  # some collide, some miss
        g[:, 0] = rng.uniform(0, 1, len(g))
        dump[f] = g
    r = graspscope.evaluate(dataset, dump, scene=0)
    causes = ("collision", "empty", "no_contact", "no_force_closure", "unfilled")
    lost_somewhere = set()
    for frame in r["scenes"][0]["frames"]:
        d = frame["decomposition"]
        total = np.array(d["earned"]) + sum(np.array(d["lost"][c]) for c in causes)
        np.testing.assert_allclose(total, 1.0, atol=1e-12)
        assert abs(100 * np.mean(d["earned"]) - frame["ap"]) < 1e-9
        objects = sum(np.array(o["decomposition"]["earned"]) +
                      sum(np.array(o["decomposition"]["lost"][c]) for c in causes)
                      for o in frame["objects"])
        np.testing.assert_allclose(objects + np.array(d["lost"]["unfilled"]), 1.0, atol=1e-12)
        lost_somewhere |= {c for c in causes if max(d["lost"][c]) > 0}
        assert set(frame["attrition"]) == {"read", "width_clipped", "after_nms",
                                           "far_from_objects", "after_object_cap", "ranked"}
    assert lost_somewhere, "the perturbed grasps lost AP to some cause"
    overall = r["overall"]["decomposition"]
    assert abs(100 * np.mean(overall["earned"]) - r["overall"]["ap"]) < 1e-9
    np.testing.assert_allclose(overall["earned"], r["scenes"][0]["decomposition"]["earned"])


def test_compare_matches_the_cli_and_takes_results_dicts(tmp_path, dataset):
    gt = {f: graspscope.labels_to_grasps(dataset, frame=f)[::5] for f in (0, 1)}
    cut = {f: g[:3] for f, g in gt.items()}
    a = graspscope.evaluate(dataset, gt, scene=0, output=tmp_path / "a.json")
    b = graspscope.evaluate(dataset, cut, scene=0, output=tmp_path / "b.json")
    run_cli("compare", tmp_path / "a.json", tmp_path / "b.json", "--json", tmp_path / "c.json")
    cli = json.loads((tmp_path / "c.json").read_text())
    from_paths = graspscope.compare(tmp_path / "a.json", tmp_path / "b.json")
    assert from_paths.pop("arrays")["frames"]["delta"].shape == (2,)
    assert from_paths == cli
    assert "held in memory" in cli["grasps"]["missing"]
    from_dicts = graspscope.compare(a, b)
    assert from_dicts["frames"] == cli["frames"]
    assert from_dicts["overall"]["bootstrap_ci95"] == cli["overall"]["bootstrap_ci95"]
    # Three grasps a frame leave most ranks unfilled: B's loss is mostly "unfilled".
    assert from_dicts["overall"]["delta_by_cause"]["unfilled"] > 0
    with pytest.raises(graspscope.Error, match="the top-K differ"):
        graspscope.compare(a, graspscope.evaluate(dataset, cut, scene=0, top=10))


def test_compare_grasp_by_grasp_and_as_arrays(tmp_path, dataset):
    for name, rows in (("a", slice(None, None, 5)), ("b", slice(None, None, 7))):
        for f in (0, 1):
            folder = tmp_path / name / "scene_0000" / "kinect"
            folder.mkdir(parents=True, exist_ok=True)
            np.save(folder / f"{f:04d}.npy", graspscope.labels_to_grasps(dataset, frame=f)[rows])
        graspscope.evaluate(dataset, str(tmp_path / name), scene=0,
                            output=tmp_path / f"{name}.json")
    c = graspscope.compare(tmp_path / "a.json", tmp_path / "b.json")
    g = c["grasps"]
    assert g["available"], g
    m = c["arrays"]["transition_matrix"]
    assert m.shape == (5, 6) and m.dtype == np.int64
    assert m[:, :5].sum() == g["overall"]["matched"] > 0
    assert m[:, 5].sum() == g["overall"]["gone"]
    np.testing.assert_array_equal(c["arrays"]["frames"]["delta"], [f["delta"] for f in c["frames"]])
    assert c["arrays"]["scenes"]["delta_by_cause"].shape == (1, 5)
    run_cli("compare", tmp_path / "a.json", tmp_path / "b.json", "--json", tmp_path / "c.json")
    assert json.loads((tmp_path / "c.json").read_text())["grasps"] == g
    skipped = graspscope.compare(tmp_path / "a.json", tmp_path / "b.json", grasps=False)
    assert not skipped["grasps"]["available"] and "transition_matrix" not in skipped["arrays"]


def test_evaluate_writes_the_clis_files(tmp_path, dataset):
    dump = {0: graspscope.labels_to_grasps(dataset, frame=0)[:30]}
    r = graspscope.evaluate(dataset, dump, scene=0, output=str(tmp_path / "o" / "r.json"))
    on_disk = json.loads((tmp_path / "o" / "r.json").read_text())
    assert on_disk["overall"] == r["overall"]
    assert (tmp_path / "o" / "r_verdicts" / "scene_0000" / "kinect" / "0000.npy").exists()


def test_evaluate_bad_inputs(tmp_path, dataset):
    with pytest.raises(graspscope.Error) as e:
        graspscope.evaluate(dataset, str(tmp_path / "none"), top=0)
    assert str(e.value) == keyword_error("eval", dataset, "--dump", tmp_path / "none", "--top", "0",
                                     "-o", tmp_path / "r.json")
    with pytest.raises(graspscope.Error, match="needs scene="):
        graspscope.evaluate(dataset, {0: np.zeros((0, 17))})
    with pytest.raises(graspscope.Error, match="grasp array is"):
        graspscope.evaluate(dataset, {(0, 0): np.zeros((2, 3))})


def test_render_compares_two_runs_like_the_cli(tmp_path):
    from conftest import SHARED
    parity = SHARED / "data" / "fixtures" / "eval_parity"
    if not parity.exists():
        pytest.skip("the eval_parity fixture is missing")
    args = dict(grasps=str(parity / "dumps" / "gtu"), compare=str(parity / "dumps" / "pert"),
                compare_run="b", width=320, height=180)
    graspscope.render(str(parity / "dataset"), str(tmp_path / "py.png"), **args)
    run_cli("render", parity / "dataset", "--grasps", args["grasps"], "--compare", args["compare"],
            "--compare-run", "b", "--width", "320", "--height", "180", "-o", tmp_path / "cli.png")
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    with pytest.raises(graspscope.Error, match="compare_run= must be a, b or both"):
        graspscope.render(str(parity / "dataset"), str(tmp_path / "x.png"), **{**args, "compare_run": "c"})


def test_explain_matches_the_cli(tmp_path):
    from conftest import SHARED
    parity = SHARED / "data" / "fixtures" / "eval_parity"
    if not parity.exists():
        pytest.skip("the eval_parity fixture is missing")
    ds, dump = parity / "dataset", parity / "dumps" / "pert"
    x = graspscope.explain(ds, dump, scene=0, frame=0, row=436, output=tmp_path / "py.png",
                           width=320, height=240)
    run_cli("explain", ds, "--dump", dump, "--scene", "0", "--frame", "0", "--row", "436",
            "--json", tmp_path / "cli.json", "-o", tmp_path / "cli.png", "--width", "320",
            "--height", "240")
    cli = json.loads((tmp_path / "cli.json").read_text())
    x.pop("seconds"), cli.pop("seconds")
    assert x == cli
    assert x["min_mu"] == 0.6 and x["rank"] == 0 and len(x["contacts"]) == 2
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    with pytest.raises(graspscope.Error, match=r"row= 600 is out of range: the frame has 600"):
        graspscope.explain(ds, dump, scene=0, frame=0, row=600)


def test_label_object_writes_a_model_the_cli_reads(tmp_path, dataset):
    mesh = pathlib.Path(dataset) / "models" / "000" / "textured.obj"
    r = graspscope.label_object(mesh, tmp_path / "ds", 4, spacing=0.03, sdf_dim=40)
    assert r["labelled"] and r["label_points"] > 0 and r["repair"]["watertight"]
    for f in ("models/004/textured.obj", "models/004/nontextured.ply", "models/004/textured.sdf",
              "grasp_label/004_labels.npz"):
        assert (tmp_path / "ds" / f).exists(), f
    z = np.load(tmp_path / "ds" / "grasp_label" / "004_labels.npz")
    assert z["scores"].shape == (r["label_points"], 300, 12, 4) and z["collision"].dtype == bool
    assert not graspscope.label_object(mesh, tmp_path / "ds", 4, spacing=0.03, sdf_dim=40)["labelled"]
    with pytest.raises(graspscope.Error, match="id= must be a model id 0-999"):
        graspscope.label_object(mesh, tmp_path / "ds", -2)


def test_import_capture_writes_a_scene_and_names_keywords_in_errors(tmp_path, real_frame):
    frame = pathlib.Path(real_frame)
    r = graspscope.import_capture(frame / "color.png", frame / "depth.png", frame / "meta.mat",
                                  tmp_path / "ds", 2, camera="kinect")
    assert r["frames"] == 1 and r["size"] == (1280, 720) and r["depth_scale"] == 1000
    assert 0.4 < r["camera_height"] < 0.5 and 0.5 < r["mask_fraction"] < 0.9
    cam = tmp_path / "ds" / "scenes" / "scene_0002" / "kinect"
    assert np.allclose(np.load(cam / "camera_poses.npy"), np.eye(4)[None])
    table = np.load(cam / "cam0_wrt_table.npy")
    assert np.allclose(table[:3, :3] @ table[:3, :3].T, np.eye(3))
    f = graspscope.load_frame(tmp_path / "ds", scene=2, camera="kinect")
    whole = graspscope.load_frame(tmp_path / "ds", scene=2, camera="kinect", no_mask=True)
    assert 100000 < len(f.points) < len(whole.points)  # the workspace mask cuts the cloud
    with pytest.raises(graspscope.Error, match="depth_scale= 0: must be a positive"):
        graspscope.import_capture(frame / "color.png", frame / "depth.png", frame / "meta.mat",
                                  tmp_path / "other", 0, camera="kinect", depth_scale=0)
    assert not (tmp_path / "other" / "scenes").exists()
    with pytest.raises(graspscope.Error, match="color= must be a path or a list of paths"):
        graspscope.import_capture(3, frame / "depth.png", frame / "meta.mat", tmp_path / "o", 0)
    with pytest.raises(graspscope.Error, match="exists already"):
        graspscope.import_capture(frame / "color.png", frame / "depth.png", frame / "meta.mat",
                                  tmp_path / "ds", 2, camera="kinect")


def test_annotate_scene_poses_snaps_and_writes(tmp_path, dataset):
    import shutil
    root = tmp_path / "ds"
    shutil.copytree(dataset, root)
    cam = root / "scenes" / "scene_0000" / "kinect"
    truth = (cam / "annotations" / "0000.xml").read_text()
    shutil.rmtree(cam / "annotations")
    obj_id = int(truth.split("<obj_id>")[1].split("<")[0])
    pos = [float(v) for v in truth.split("<pos_in_world>")[1].split("<")[0].split()]
    pose = [1, 0, 0, pos[0] + 0.005, 0, 1, 0, pos[1], 0, 0, 1, pos[2], 0, 0, 0, 1]
    with pytest.raises(graspscope.Error, match="actions=: action 1: unknown action \"snapp\""):
        graspscope.annotate_scene(root, 0, "kinect", actions=[{"select": 0}, {"snapp": True}])
    assert not (cam / "pose_annotation.json").exists()  # checked before anything ran
    lines = graspscope.annotate_scene(
        root, 0, "kinect",
        actions=[{"add": {"model": obj_id, "pose": pose}}, {"undo": True}, {"redo": True},
                 {"write_scene": {"collision_labels": False}}])
    assert lines[0].startswith("add: model %03d posed" % obj_id) and lines[1] == "undo"
    assert lines[3].startswith("write_scene: 2 frame(s), 1 objects")
    assert (cam / "annotations" / "0001.xml").exists() and (cam / "pose_annotation.json").exists()
    with pytest.raises(graspscope.Error, match="actions= must be a list"):
        graspscope.annotate_scene(root, 0, "kinect", actions={"snap": True})
