"""graspscope: see what grasp labels and models say about a scene (GraspNet-1Billion, GSNet).

The functions of the graspscope CLI over numpy arrays, in-process. They run the CLI's own C++
code (same composer, renderer, checks and error messages) and release the GIL while they work.

Inputs
    load_frame(path, ...)      a frame folder, dataset frame, .ply/.pcd/.npy cloud -> Frame
    cloud(points, ...)         a Frame from (N, 3) arrays (colours, fields)
    Frame                      .points .colors .fields .intrinsics .image_size .pixel_index
Pictures
    render(input, output=None, **flags) -> (H, W, 3) uint8; every `graspscope render` flag
    read_png(path), write_png(path, image)
Grasps (GraspNet GraspGroup rows: (N, 17) [score, width, height, depth, R (9), t (3), obj])
    nms(grasps)                graspnetAPI's NMS
    collide(input, grasps)     model-free collision check with the per-part report
    labels_to_grasps(dataset, scene, frame, camera)
Ground truth and evaluation
    graspness(dataset, scene, frame, camera)      point graspness, (N, 1) float64
    evaluate(dataset, dump_dir | {frame: grasps}) AP tables, accuracy array, verdicts
GSNet
    detect(input, model='default')                end_points dict (LibTorch plugin loaded on
                                                  first use)

Errors are graspscope.Error (a RuntimeError) with the message the CLI prints after
"graspscope: error: ". set_log_level('info') shows what the CLI would print.
"""

import os as _os
import tempfile as _tempfile

import numpy as _np

from ._graspscope import (Error, Frame, cloud, collide, detect, graspness,  # noqa: F401
                          labels_to_grasps, load_frame, nms, read_png, set_log_level,
                          write_png)
from . import _graspscope

Error.__module__ = __name__  # tracebacks say graspscope.Error

__all__ = ["Error", "Frame", "load_frame", "cloud", "render", "read_png", "write_png", "nms",
           "collide", "labels_to_grasps", "graspness", "evaluate", "detect", "set_log_level",
           "render_flags"]


def _flag_value(name, value):
    """One keyword's value as the CLI spells it."""
    if isinstance(value, (tuple, list, _np.ndarray)):
        sep = ":" if name in ("range", "grasp_range") else ","
        return sep.join(repr(float(v)) if name in ("range", "grasp_range") else str(v)
                        for v in value)
    return str(value)


def render_flags():
    """The flags of `graspscope render`: render()'s keywords are these, '-' written '_'."""
    return _graspscope._render_help()


def render(input, output=None, *, grasps=None, view=None, bundle=None, fields=None,
           legend=True, **flags):
    """Renders an input like `graspscope render` and returns the picture.

    input   a path (frame folder, dataset root with scene=/frame=/camera=, cloud file,
            'builtin:tabletop', a bundle .npz), a Frame, or an (N, 3) points array.
    output  also write this PNG (the CLI's exact bytes); None: only return the array.
    grasps  (N, 17) GraspGroup array or a .npy path / dump folder; drawn as the top 50 after
            grasp NMS by default (nms=False: without it; with verdicts= NMS is off unless
            nms=True), collision=True, show_collided=True, min_score=, grasp_range=(0, 1), ...
    view    'sensor', 'orbit', 'fit', a view JSON path, or a view dict (as --save-view writes).
    bundle  GSNet end_points: a bundle .npz path or the dict detect() returns (or any dict of
            GSNet's end_points names as numpy arrays, e.g. dumped from graspness_implementation).
    fields  {name: FILE.npy or (N,) array} extra per-point fields (arrays need an array input
            or a Frame, which then is drawn as loaded).
    legend  False: no colour legend (--no-legend).
    **flags every other flag of `graspscope render` (see render_flags()): color='graspness',
            colormap='turbo', range=(0, 1), width=, height=, azimuth=, elevation=, zoom=,
            point_size=, background=(255, 255, 255) or 'white', hide_background=True, model=,
            scene=, frame=, camera=, verdicts=, landscape=, ... True adds a bare flag.

    Returns an (H, W, 3) uint8 view of the picture (no copy; np.ascontiguousarray for libraries
    that need packed rows). Its pixels are those of the CLI's PNG for the same flags.
    Raises graspscope.Error with the CLI's message (unknown keywords included).
    """
    with _tempfile.TemporaryDirectory(prefix="graspscope_render_") as tmp:
        frame, args = _input_args(input, flags, fields)
        if output is not None:
            args += ["-o", _os.fspath(output)]
        if view is not None:
            if isinstance(view, dict):
                import json
                path = _os.path.join(tmp, "view.json")
                with open(path, "w") as f:
                    json.dump(view, f)
                view = path
            args += ["--view", _os.fspath(view)]
        if bundle is not None:
            args += ["--bundle", _bundle_path(bundle, tmp)]
        if not legend:
            args.append("--no-legend")
        memory_grasps = None
        if grasps is not None:
            if isinstance(grasps, (str, _os.PathLike)):
                args += ["--grasps", _os.fspath(grasps)]
            else:
                memory_grasps = grasps
        for name, value in flags.items():
            if value is False and name == "nms":  # NMS is on by default, as in the CLI
                args.append("--no-nms")
                continue
            if value is None or value is False:
                continue
            flag = "--" + name.replace("_", "-")
            args += [flag] if value is True else [flag, _flag_value(name, value)]
        image, _size = _graspscope._render(args, frame, memory_grasps)
        return image


def _input_args(input, flags, fields):
    """(the Frame to hand over in memory or None, the INPUT and its input flags)."""
    fields = dict(fields or {})
    arrays = {k: v for k, v in fields.items() if not isinstance(v, (str, _os.PathLike))}
    files = [a for k, v in fields.items() if k not in arrays
             for a in ("--field", k + "=" + _os.fspath(v))]
    if isinstance(input, (str, _os.PathLike)) and not arrays:
        return None, [_os.fspath(input)] + files
    if isinstance(input, (str, _os.PathLike)):
        keep = {k: flags.pop(k) for k in ("scene", "frame", "camera", "label") if k in flags}
        input = load_frame(_os.fspath(input), fields=arrays, **keep)
    elif not isinstance(input, Frame):
        input = cloud(input, fields=arrays)
    elif arrays:
        raise Error("render: array fields go with a path or points array input, not a loaded "
                    "Frame (pass fields= to load_frame or cloud instead)")
    if input._load_args is not None:  # loaded from files: load them again, as the CLI does
        return None, list(input._load_args) + files
    return input, [input.source] + files


_BUNDLE_KEYS = ("point_clouds", "objectness_score", "graspness_score", "xyz_graspable",
                "view_score", "grasp_top_view_inds", "grasp_score_pred", "grasp_width_pred",
                "grasps")


def _bundle_path(bundle, tmp):
    if isinstance(bundle, (str, _os.PathLike)):
        return _os.fspath(bundle)
    path = _os.path.join(tmp, "bundle.npz")
    _np.savez(path, **{k: _np.asarray(v) for k, v in bundle.items() if k in _BUNDLE_KEYS})
    return path


def _selection(value):
    if value is None:
        return ""
    if isinstance(value, int):
        return str(value)
    if isinstance(value, (tuple, list, range)):
        values = list(value)
        return "%d:%d" % (min(values), max(values) + 1)
    return str(value)


def evaluate(dataset, dump, *, camera="kinect", scenes=None, frames=None, scene=None, top=50,
             max_width=0.1, missing_as_empty=False, output=None, verdicts=True):
    """GraspNet-1Billion AP of predictions (`graspscope eval`), with a verdict per grasp.

    dump     a dump folder (DUMP/scene_XXXX/<camera>/NNNN.npy), or a dict of GraspGroup arrays
             {frame: grasps} (with scene=) or {(scene, frame): grasps}.
    scenes   one id, (first, last) ids, 'A:B' (B excluded) or None (all; for a dict, its own).
    frames   the same for frames (None: all; for a dict, the span of its frames).
    top, max_width, missing_as_empty: as the CLI's --top, --max-width, --missing-as-empty.
    output   also write the CLI's files: NAME.json, NAME_accuracy.npy and (verdicts=True)
             NAME_verdicts/.

    Returns the results JSON the CLI writes, as a dict (AP values in %: 'overall', 'splits',
    'scenes' with per-frame tables), plus 'accuracy' (graspnetAPI's res array, (scenes, frames,
    K, 6)) and 'verdicts' {(scene, frame): (N, len(verdict_columns)) float64, one row per dump
    row}.
    """
    with _tempfile.TemporaryDirectory(prefix="graspscope_eval_") as tmp:
        if isinstance(dump, dict):
            keys = [(scene, k) if not isinstance(k, tuple) else k for k in dump]
            if any(s is None for s, _ in keys):
                raise Error("evaluate: a {frame: grasps} dump needs scene=")
            for (s, f), grasps in zip(keys, dump.values()):
                d = _os.path.join(tmp, "scene_%04d" % s, camera)
                _os.makedirs(d, exist_ok=True)
                _np.save(_os.path.join(d, "%04d.npy" % f), _np.asarray(grasps))
            if scenes is None:
                scenes = sorted({s for s, _ in keys})
            if frames is None:
                frames = sorted({f for _, f in keys})
            dump = tmp
        import json
        text, accuracy, verdict_rows, columns = _graspscope._evaluate(
            _os.fspath(dataset), _os.fspath(dump), camera, _selection(scenes),
            _selection(frames), top, max_width, missing_as_empty,
            "" if output is None else _os.fspath(output), not verdicts)
        results = json.loads(text)
        results["accuracy"] = accuracy
        results["verdicts"] = verdict_rows
        return results


for _f in (render, evaluate, render_flags):
    _f.__module__ = __name__
