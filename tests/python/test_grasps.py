"""nms, collide and labels_to_grasps against `graspscope nms`, `collide --report` and
`labels-to-grasps` on the same inputs: identical rows and reports."""
import json

import numpy as np
import pytest

import graspscope
from conftest import cli_error, keyword_error, random_grasps, run_cli


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_nms_rows_match_the_cli(tmp_path, dtype):
    g = random_grasps(3000, seed=2).astype(dtype)
    np.save(tmp_path / "g.npy", g)
    run_cli("nms", tmp_path / "g.npy", "-o", tmp_path / "kept.npy")
    kept = graspscope.nms(g)
    expected = np.load(tmp_path / "kept.npy")
    assert kept.dtype == np.float64 and 0 < len(kept) < len(g)
    np.testing.assert_array_equal(kept, expected)


def test_nms_thresholds_and_empty(tmp_path):
    g = random_grasps(500, seed=4)
    np.save(tmp_path / "g.npy", g)
    run_cli("nms", tmp_path / "g.npy", "-o", tmp_path / "k.npy", "--translation", "0.1",
            "--rotation-deg", "60")
    np.testing.assert_array_equal(graspscope.nms(g, translation=0.1, rotation_deg=60),
                                  np.load(tmp_path / "k.npy"))
    assert graspscope.nms(np.zeros((0, 17), np.float32)).shape == (0, 17)


def test_nms_bad_inputs(tmp_path):
    bad = np.zeros((3, 5))
    np.save(tmp_path / "bad.npy", bad)
    with pytest.raises(graspscope.Error) as e:
        graspscope.nms(bad)
    cli = cli_error("nms", tmp_path / "bad.npy", "-o", tmp_path / "k.npy")
    # The same problem, each naming its own source (the file, or 'grasps').
    assert str(e.value).split(": ", 1)[1] == cli.split(": ", 1)[1]
    not_rotation = random_grasps(4)
    not_rotation[2, 4:13] = 2
    with pytest.raises(graspscope.Error, match="row 2"):
        graspscope.nms(not_rotation)
    with pytest.raises(graspscope.Error, match="expected float32 or float64"):
        graspscope.nms(np.zeros((2, 17), np.int32))
    with pytest.raises(graspscope.Error, match="must be >= 0"):
        graspscope.nms(random_grasps(4), translation=-1)


def test_collide_report_matches_the_cli(tmp_path, dataset, gt_grasps):
    g = gt_grasps[::7]
    np.save(tmp_path / "g.npy", g)
    run_cli("collide", dataset, "--frame", "0", "--grasps", tmp_path / "g.npy", "-o",
            tmp_path / "mask.npy", "--report", tmp_path / "r.json", "--voxel", "0.005")
    r = graspscope.collide(dataset, g, frame=0, voxel=0.005)
    np.testing.assert_array_equal(r["collides"], np.load(tmp_path / "mask.npy"))
    report = json.loads((tmp_path / "r.json").read_text())
    assert r["parameters"] == report["parameters"]
    rows = report["per_grasp"]
    assert len(rows) == len(g) and any(row["collides"] for row in rows)
    for i, row in enumerate(rows):
        assert (r["collides"][i], r["empty"][i], r["inner_points"][i]) == \
            (row["collides"], row["empty"], row["inner_points"])
        assert r["iou"][i] == row["iou"] and r["worst_part"][i] == row["worst_part"]
        assert {k: int(v[i]) for k, v in r["part_points"].items()} == row["part_points"]


def test_collide_accepts_frames_and_arrays(dataset, gt_grasps):
    f = graspscope.load_frame(dataset, frame=0)
    by_path = graspscope.collide(dataset, gt_grasps[:50], frame=0)
    by_frame = graspscope.collide(f, gt_grasps[:50])
    by_array = graspscope.collide(np.array(f.points), gt_grasps[:50])
    for r in (by_frame, by_array):
        np.testing.assert_array_equal(r["collides"], by_path["collides"])
        np.testing.assert_array_equal(r["iou"], by_path["iou"])
    with pytest.raises(graspscope.Error, match="voxel= must be > 0"):
        graspscope.collide(f, gt_grasps[:5], voxel=0)


def test_labels_to_grasps_matches_the_cli(tmp_path, dataset):
    run_cli("labels-to-grasps", dataset, "--frame", "1", "--friction", "0.6", "-o",
            tmp_path / "gt.npy")
    g = graspscope.labels_to_grasps(dataset, frame=1, friction=0.6)
    assert len(g) > 0
    np.testing.assert_array_equal(g, np.load(tmp_path / "gt.npy"))
    with pytest.raises(graspscope.Error) as e:
        graspscope.labels_to_grasps(dataset, friction=2)
    assert str(e.value) == keyword_error("labels-to-grasps", dataset, "--friction", "2", "-o",
                                     tmp_path / "x.npy")
    with pytest.raises(graspscope.Error, match="is not a dataset root"):
        graspscope.labels_to_grasps(str(tmp_path))
