"""graspscope: see what grasp labels and models say about a scene (GraspNet-1Billion, GSNet).

The functions of the graspscope CLI over numpy arrays, in-process. They run the CLI's own C++
code (same composer, renderer, checks and numbers) and release the GIL while they work.

Inputs
    load_frame(path, ...)      a frame folder, dataset frame, .ply/.pcd/.npy cloud -> Frame
    cloud(points, ...)         a Frame from (N, 3) arrays (colours, fields)
    Frame                      .points .colors .fields .intrinsics .image_size .pixel_index
Pictures
    render(input, output=None, **keywords) -> (H, W, 3) uint8; every `graspscope render` flag
    read_png(path), write_png(path, image)
Grasps (GraspNet GraspGroup rows: (N, 17) [score, width, height, depth, R (9), t (3), obj])
    nms(grasps, translation=, rotation_deg=)   graspnetAPI's NMS
    collide(input, grasps)                     model-free collision check, per-part report
    labels_to_grasps(dataset, scene, frame, camera)
Ground truth and evaluation
    graspness(dataset, scene, frame, camera)      point graspness, (N, 1) float64
    evaluate(dataset, dump_dir | {frame: grasps}) AP tables, accuracy array, verdicts, and
                                                  where the AP went (decomposition)
    compare(a, b)                                 two runs: delta AP by cause, bootstrap, sign test
GSNet
    detect(input, model='default')                end_points dict (LibTorch plugin loaded on
                                                  first use)

Units: metres for lengths and positions, degrees for angles (rotation_deg), scores as in
graspnetAPI. Paths may be str or pathlib.Path. Errors are graspscope.Error (a RuntimeError)
with the message the CLI prints after "graspscope: error: ", naming keywords where the CLI
names flags. set_log_level('info') shows what the CLI would print.

Threads: every heavy function takes threads= (default None: the CPUs this process may run on,
as `taskset` or a container sets them; LibTorch included). GRASPSCOPE_TORCH_THREADS sets
LibTorch's threads when threads= is not given. detect() puts torch's and OpenBLAS's own
thread counts back when it returns, and runs on one thread in a child forked after it ran
(multiprocessing with fork, DataLoader workers): GNU OpenMP's pool does not survive fork().
"""

import copyreg as _copyreg
import difflib as _difflib
import json as _json
import os as _os
import re as _re

import numpy as _np

from . import _graspscope as _c
from ._graspscope import Error, Frame

Error.__module__ = __name__  # tracebacks say graspscope.Error

__version__ = _c.__version__

__all__ = ["Error", "Frame", "load_frame", "cloud", "render", "read_png", "write_png", "nms",
           "collide", "labels_to_grasps", "graspness", "evaluate", "compare", "explain", "label_object", "import_capture", "annotate_scene", "detect",
           "set_log_level",
           "render_flags", "__version__"]

_FLAG = _re.compile(r"--([a-z][a-z0-9]*(?:-[a-z0-9]+)*)")


def _keyword_message(message, keywords):
    """The CLI's message with each flag that is one of `keywords` written as `name=`."""
    def name(m):
        k = m.group(1).replace("-", "_")
        return k + "=" if k in keywords else m.group(0)
    return _FLAG.sub(name, message)


class _Call:
    """One call into the C++ core: thread cap for its duration, messages in keywords."""

    def __init__(self, threads, keywords):
        if threads is not None and (not isinstance(threads, int) or isinstance(threads, bool)
                                    or threads < 1):
            raise Error("threads= must be a whole number >= 1 (or None: every CPU this process "
                        "may use), not %r" % (threads,))
        self.threads, self.keywords, self.previous = threads, keywords, None

    def __enter__(self):
        if self.threads is not None:
            self.previous = _c._set_thread_limit(self.threads)
        return self

    def __exit__(self, kind, error, trace):
        if self.threads is not None:
            _c._set_thread_limit(self.previous)
        if isinstance(error, Error):
            text = _keyword_message(str(error), self.keywords)
            if text != str(error):
                raise Error(text).with_traceback(trace) from None
        return False


def _path(value, keyword):
    """A str or os.PathLike as a str; anything else is refused naming the keyword."""
    if isinstance(value, (str, _os.PathLike)):
        return _os.fspath(value)
    raise Error("%s= must be a path (str or pathlib.Path), not %s" % (keyword,
                                                                    type(value).__name__))


def _optional_path(value, keyword):
    return "" if value is None else _path(value, keyword)


def _as_input(value):
    """A path-like input as str; Frames and arrays as they are."""
    return _os.fspath(value) if isinstance(value, _os.PathLike) else value


def _unit_uint8(array, what):
    """uint8 as is; floats in [0, 1] (Open3D's colours, matplotlib images) scaled to 0..255;
    other numbers refused, never wrapped or truncated to black."""
    a = _np.asarray(array)
    if a.dtype == _np.uint8:
        return a
    if a.dtype.kind == "f":
        if a.size and not _np.all(_np.isfinite(a)):
            raise Error("%s: float values must be finite" % what)
        if a.size and (a.min() < 0 or a.max() > 1):
            raise Error("%s: float values must lie in [0, 1] (found %g to %g); pass uint8 for "
                        "0..255" % (what, float(a.min()), float(a.max())))
        return _np.rint(a * 255.0).astype(_np.uint8)
    if a.dtype.kind in "iub":
        if a.size and (a.min() < 0 or a.max() > 255):
            raise Error("%s: integer values must lie in 0..255 (found %d to %d)"
                        % (what, int(a.min()), int(a.max())))
        return a.astype(_np.uint8)
    raise Error("%s must be numbers (uint8, or floats in [0, 1]), not %s" % (what, a.dtype))


def _field_dict(fields):
    return {str(k): (_os.fspath(v) if isinstance(v, _os.PathLike) else v)
            for k, v in dict(fields or {}).items()}


def set_log_level(level):
    """'quiet' (warnings only, the default), 'info' (what the CLI prints) or 'debug' (stage
    timings)."""
    _c.set_log_level(level)


def load_frame(path, *, scene=0, frame=0, camera="kinect", label=None, no_mask=False,
               drop_nan=False, fields=None, graspness=False):
    """Loads an INPUT as `graspscope render` does and returns a Frame.

    path       a frame folder (color.png, depth.png, meta.mat[, workspace_mask.png]), a dataset
               root in the GraspNet layout (scene, frame, camera pick the frame), a .ply/.pcd/
               .npy cloud or 'builtin:tabletop'.
    label      a label image for a frame folder; no_mask: ignore the workspace mask (a frame
               folder's workspace_mask.png, an imported capture's workspace_mask/).
    drop_nan   drop NaN/inf points of a cloud file instead of refusing the file.
    fields     {name: FILE.npy or (N,) array} extra per-point fields.
    graspness  a dataset frame's GraspNet-masked cloud with its ground-truth field 'graspness'.
    Positions are metres in the camera frame for RGB-D frames.
    """
    with _Call(None, {"scene", "frame", "camera", "label", "no_mask", "drop_nan", "field"}):
        return _c.load_frame(_path(path, "path"), scene, frame, camera,
                             _optional_path(label, "label"), no_mask, drop_nan,
                             _field_dict(fields), graspness)


def cloud(points, colors=None, *, fields=None, drop_nan=False, name="points"):
    """A Frame from arrays, checked like a .npy cloud file.

    points  (N, 3) float32/float64, metres.
    colors  (N, 3) uint8, or floats in [0, 1] (np.asarray(pcd.colors) from Open3D).
    fields  {name: (N,) array}; the field 'height' (metres above the fitted table plane) is
            added. drop_nan drops NaN/inf points instead of refusing them.
    """
    if colors is not None:
        colors = _unit_uint8(colors, name + ": colors")
    return _c.cloud(points, colors, _field_dict(fields), drop_nan, name)


def _frame_state(frame):
    """Pickling: how to build the frame again (a DataLoader worker can return a Frame)."""
    s = frame._state
    arrays = {k: _np.array(frame.fields[k]) for k in s["array_fields"]}
    if s["from_arrays"]:
        colors = None if frame.colors is None else _np.array(frame.colors)
        return _rebuild_cloud, (_np.array(frame.points), colors, arrays, s["path"])
    fields = dict(s["field_files"], **arrays)
    kwargs = dict(scene=s["scene"], frame=s["frame"], camera=s["camera"],
                  label=s["label"] or None, no_mask=s["no_mask"], drop_nan=s["drop_nan"],
                  fields=fields, graspness=s["graspness"])
    return _rebuild_frame, (s["path"], kwargs)


def _rebuild_cloud(points, colors, fields, name):
    return cloud(points, colors, fields=fields, name=name)


def _rebuild_frame(path, kwargs):
    return load_frame(path, **kwargs)


_copyreg.pickle(Frame, _frame_state)


def read_png(path):
    """Decodes a PNG to an (H, W, C) uint8 (or uint16) array, as stored."""
    return _c.read_png(_path(path, "path"))


def write_png(path, image):
    """Writes an (H, W, 3|4) image as an RGB PNG, atomically (libpng level 1, as render).
    image: uint8, or floats in [0, 1] (scaled to 0..255); other ranges are refused."""
    return _c.write_png(_path(path, "path"), _unit_uint8(image, _os.fspath(path)))


def render_flags():
    """render()'s keywords, one per line with its help (each is a `graspscope render` flag,
    '_' written '-'; a switch is True or False)."""
    rows = sorted(_c._render_keywords())
    width = max(len(k) for k, _, _ in rows) + 3
    lines = ["render(input, output=None, *, grasps=, view=, bundle=, fields=, legend=, threads=,"
             " **keywords); keywords:"]
    for key, kind, help in rows:
        lines.append("  %-*s%s%s" % (width, key + "=", "(True/False) " if kind == "switch" else "",
                                     help))
    return "\n".join(lines) + "\n"


def _render_keywords():
    return {k for k, _, _ in _c._render_keywords()}


def _setting_text(name, value):
    """A display setting's value as text: ranges (lo, hi) as "lo:hi", colours as "r,g,b"."""
    if isinstance(value, (tuple, list, _np.ndarray)):
        sep = ":" if name in ("range", "grasp_range") else ","
        return sep.join(repr(float(v)) if sep == ":" else str(v) for v in value)
    if isinstance(value, _np.generic):
        return value.item()  # numpy scalars as Python's int, float and bool
    return value  # checked in C++, with the keyword named


_PATH_KEYWORDS = {"verdicts", "compare", "compare_verdicts", "landscape_json", "landscape_closeup", "gripper", "model",
                  "label", "save_view", "annotations"}


def render(input, output=None, *, grasps=None, view=None, bundle=None, fields=None,
           legend=True, threads=None, **keywords):
    """Renders an input like `graspscope render` and returns the picture.

    input   a path (frame folder, dataset root with scene=/frame=/camera=, cloud file,
            'builtin:tabletop', a bundle .npz), a Frame, or an (N, 3) points array (metres).
    output  also write this PNG (the CLI's exact bytes); None: only return the array.
    grasps  (N, 17) GraspGroup array or a .npy path / dump folder; drawn as the top 50 after
            grasp NMS by default (nms=False: without it; with verdicts= NMS is off unless
            nms=True), collision=True, show_collided=True, min_score=, grasp_range=(0, 1), ...
    view    'sensor', 'orbit', 'fit', a view JSON path, or a view dict (as save_view= writes).
    bundle  GSNet end_points: a bundle .npz path or the dict detect() returns (or any dict of
            GSNet's end_points names as numpy arrays, e.g. dumped from graspness_implementation).
    fields  {name: FILE.npy or (N,) array} extra per-point fields (arrays need an array input
            or a Frame, which then is drawn as loaded).
    legend  False: no colour legend.
    threads see the module's help.
    **keywords every other setting of `graspscope render` (render_flags() lists them):
            color='graspness', colormap='turbo', range=(0, 1), width=, height= (pixels),
            azimuth=, elevation= (degrees), zoom=, point_size= (pixels),
            background=(255, 255, 255) or 'white', hide_background=True, model=, scene=,
            frame=, camera=, verdicts= (a path), landscape=, ...

    Returns an (H, W, 3) uint8 view of the picture (no copy; np.ascontiguousarray for libraries
    that need packed rows). Its pixels are those of the CLI's PNG for the same flags.
    Raises graspscope.Error naming the keyword (unknown keywords included).
    """
    known = _render_keywords()
    for k in keywords:
        if k not in known:
            close = _difflib.get_close_matches(
                k, sorted(known | {"grasps", "view", "bundle", "fields", "legend", "output"}), n=1)
            raise Error("render: no keyword '%s'%s (render_flags() lists them)"
                        % (k, " (did you mean %s=?)" % close[0] if close else ""))
    for k in _PATH_KEYWORDS & set(keywords):
        if keywords[k] is not None and not isinstance(keywords[k], (str, _os.PathLike)):
            raise Error("render: %s= takes a path, not %s%s" % (
                k, type(keywords[k]).__name__,
                " (write the array with numpy.save, as `graspscope eval` writes verdicts)"
                if isinstance(keywords[k], _np.ndarray) else ""))
    names = known | {"grasps", "view", "bundle", "fields", "field", "legend", "output"}
    with _Call(threads, names):
        kw = {k: _os.fspath(v) if isinstance(v, _os.PathLike) else _setting_text(k, v)
              for k, v in keywords.items() if v is not None}
        path, frame, files = _render_input(_as_input(input), kw, fields)
        if output is not None:
            kw["output"] = _path(output, "output")
        view_json = None
        if isinstance(view, dict):
            view_json = _json.dumps(view)  # parsed in C++ as a view file would be: no file
        elif view is not None:
            kw["view"] = _path(view, "view")
        memory_bundle = None
        if isinstance(bundle, dict):
            memory_bundle = _bundle_arrays(bundle)
        elif bundle is not None:
            kw["bundle"] = _path(bundle, "bundle")
        if not legend:
            kw["legend"] = False
        memory_grasps = None
        if grasps is not None:
            if isinstance(grasps, (str, _os.PathLike)):
                kw["grasps"] = _os.fspath(grasps)
            else:
                memory_grasps = grasps
        image, _size = _c._render(path, frame, memory_grasps, memory_bundle, view_json, files, kw)
        return image


def _render_input(input, keywords, fields):
    """(the INPUT path or None, the Frame to hand over in memory or None, NAME=FILE fields)."""
    fields = _field_dict(fields)
    arrays = {k: v for k, v in fields.items() if not isinstance(v, str)}
    files = [k + "=" + v for k, v in fields.items() if k not in arrays]
    if isinstance(input, str) and not arrays:
        return input, None, files
    if isinstance(input, str):
        keep = {k: keywords.pop(k) for k in ("scene", "frame", "camera", "label")
                if k in keywords}
        input = load_frame(input, fields=arrays, **keep)
    elif not isinstance(input, Frame):
        input = cloud(input, fields=arrays)
    elif arrays:
        raise Error("render: array fields go with a path or points array input, not a loaded "
                    "Frame (pass fields= to load_frame or cloud instead)")
    if input._load_args is not None:
        # Loaded from files: drawn from them again, because a dataset frame's picture needs
        # its scene (ground-truth graspness, the annotation sidecar, the view's frame id),
        # which a Frame does not carry.
        return _frame_path_keywords(input, keywords, files)
    return input.source, input, files


def _frame_path_keywords(frame, keywords, files):
    """A loaded Frame's path, with its load settings as render() keywords."""
    load = dict(frame._load_args)
    path = load.pop("input")
    files = files + list(load.pop("fields"))
    for key, value in load.items():
        keywords.setdefault(key, value)
    return path, None, files


_BUNDLE_KEYS = ("point_clouds", "objectness_score", "graspness_score", "xyz_graspable",
                "view_score", "grasp_top_view_inds", "grasp_score_pred", "grasp_width_pred",
                "grasps")


def _bundle_arrays(bundle):
    """GSNet's end_points dict as C-contiguous native-order arrays under their names (other
    keys such as 'info' are ignored; empty seed arrays are left out, as `detect -o` does)."""
    out = {}
    for k, v in bundle.items():
        if k not in _BUNDLE_KEYS:
            continue
        a = _np.ascontiguousarray(_np.asarray(v))
        if a.dtype.byteorder == ">":
            a = a.astype(a.dtype.newbyteorder("<"))
        if a.size:
            out[k] = a
    return out


def nms(grasps, *, translation=0.03, rotation_deg=30.0, threads=None):
    """Grasp NMS with graspnetAPI's semantics (`graspscope nms`).

    grasps        (N, 17) float32/float64 (gg.grasp_group_array).
    translation   metres; rotation_deg: DEGREES (graspnetAPI's GraspGroup.nms takes radians:
                  nms(g, rotation_deg=np.degrees(r))). Keyword-only, so a radian value cannot
                  slip in by position. A grasp is dropped when a better one is closer than
                  both.
    Returns the kept rows, (M, 17) float64, score descending: the rows `graspscope nms` writes.
    """
    with _Call(threads, {"translation", "rotation_deg"}):
        return _c.nms(grasps, translation, rotation_deg)


def collide(input, grasps, *, voxel=0.01, approach=0.05, threshold=0.01, empty_threshold=0.01,
            gripper=None, scene=0, frame=0, camera="kinect", threads=None):
    """The model-free collision check of graspnet-baseline (`graspscope collide`).

    input      a Frame, an (N, 3) points array (metres) or an INPUT path (scene/frame/camera
               for a dataset root); grasps (N, 17).
    voxel, approach, threshold, empty_threshold: metres, as the CLI's flags.
    gripper    a gripper JSON (assets/grippers/graspnet.json's layout); None: the default.
    Returns {'collides': bool (N,), 'empty': bool (N,), 'iou': (N,), 'inner_points': (N,),
    'part_points': {part: (N,)}, 'worst_part': [str], 'parameters'}: the mask and the per-part
    report of `collide -o MASK.npy --report R.json`.
    """
    with _Call(threads, {"voxel", "approach", "threshold", "empty_threshold", "gripper",
                         "scene", "frame", "camera"}):
        return _c.collide(_as_input(input), grasps, voxel, approach, threshold,
                          empty_threshold, _optional_path(gripper, "gripper"), scene, frame,
                          camera)


def labels_to_grasps(dataset, scene=0, frame=0, camera="kinect", *, friction=0.4,
                     threads=None):
    """Ground-truth grasps of a dataset frame as graspnetAPI's loadGrasp gives them
    (`graspscope labels-to-grasps`): 0 < mu <= friction, no scene collision, score 1.1 - mu.
    Returns (N, 17) float64 (metres, camera frame)."""
    with _Call(threads, {"scene", "frame", "camera", "friction"}):
        return _c.labels_to_grasps(_path(dataset, "dataset"), scene, frame, camera, friction)


def graspness(dataset, scene=0, frame=0, camera="kinect", *, friction=0.8, measure="feasible",
              object_level=False, threads=None):
    """Ground-truth point graspness of one dataset frame (`graspscope graspness`): (N, 1)
    float64, one value per point of GraspNet's masked cloud (the points of
    load_frame(dataset, scene=, frame=, camera=, graspness=True)), min-max normalised. The
    values the verb writes to graspness/scene_XXXX/<camera>/NNNN.npy; nothing is written."""
    with _Call(threads, {"scene", "frame", "camera", "friction", "measure", "object_level"}):
        return _c.graspness(_path(dataset, "dataset"), scene, frame, camera, friction, measure,
                            object_level)


def _selection(value, keyword):
    if value is None:
        return ""
    if isinstance(value, bool):
        raise Error("evaluate: %s= takes ids, not %r" % (keyword, value))
    if isinstance(value, int):
        return str(value)
    if isinstance(value, (tuple, list, range)):
        values = list(value)
        if not values:
            raise Error("evaluate: %s= is empty" % keyword)
        return "%d:%d" % (min(values), max(values) + 1)
    return str(value)


def evaluate(dataset, dump, *, camera="kinect", scenes=None, frames=None, scene=None, top=50,
             max_width=0.1, missing_as_empty=False, output=None, verdicts=True, threads=None):
    """GraspNet-1Billion AP of predictions (`graspscope eval`), with a verdict per grasp.

    dump     a dump folder (DUMP/scene_XXXX/<camera>/NNNN.npy), or a dict of GraspGroup arrays
             {frame: grasps} (with scene=) or {(scene, frame): grasps}.
    scenes   one id, (first, last) ids, 'A:B' (B excluded) or None (all; for a dict, its own).
    frames   the same for frames (None: all; for a dict, the span of its frames).
    top, max_width (metres), missing_as_empty: as the CLI's --top, --max-width,
             --missing-as-empty.
    output   also write the CLI's files: NAME.json, NAME_accuracy.npy and (verdicts=True)
             NAME_verdicts/.

    Returns the results JSON the CLI writes, as a dict (AP values in %: 'overall', 'splits',
    'scenes' with per-frame tables; 'dump' is None for a dict dump), plus 'accuracy'
    (graspnetAPI's res array, (scenes, frames, K, 6)) and 'verdicts'
    {(scene, frame): (N, len(verdict_columns)) float64, one row per dump row}.
    """
    names = {"camera", "scenes", "frames", "scene", "top", "max_width", "missing_as_empty",
             "output", "verdicts", "dump"}
    in_memory = isinstance(dump, dict)
    with _Call(threads, names):
        memory = None
        if in_memory:
            if not dump:
                raise Error("evaluate: the dump dict is empty (give {frame: grasps} with scene=, "
                            "or {(scene, frame): grasps})")
            keys = [(scene, k) if not isinstance(k, tuple) else k for k in dump]
            if any(s is None for s, _ in keys):
                raise Error("evaluate: a {frame: grasps} dump needs scene=")
            memory = {(int(s), int(f)): g for (s, f), g in zip(keys, dump.values())}
            if scenes is None:
                scenes = sorted({s for s, _ in keys})
            if frames is None:
                frames = sorted({f for _, f in keys})
        text, accuracy, verdict_rows, _columns = _c._evaluate(
            _path(dataset, "dataset"), "" if in_memory else _path(dump, "dump"), camera,
            _selection(scenes, "scenes"), _selection(frames, "frames"), top, max_width,
            missing_as_empty, _optional_path(output, "output"), not verdicts, memory)
        results = _json.loads(text)
        if in_memory and "dump" in results:
            results["dump"] = None  # evaluated from the arrays: no folder holds them
        results["accuracy"] = accuracy
        results["verdicts"] = verdict_rows
        return results


def _results_text(results, name):
    """A results argument as (JSON text, the name errors use): a path or evaluate()'s dict."""
    if isinstance(results, dict):
        plain = {k: v for k, v in results.items() if k not in ("accuracy", "verdicts")}
        if plain.get("dump") is None:
            plain["dump"] = ""
        return _json.dumps(plain), name + "= (a results dict)"
    path = _path(results, name)
    with open(path, "rb") as f:
        return f.read().decode("utf-8", "replace"), path


def compare(a, b, *, resamples=10000, seed=0, grasps=True):
    """What changed between two evaluations of one dataset (`graspscope compare A B`).

    a, b     results: a results.json path written by `graspscope eval`, or evaluate()'s dict
             (a is the baseline; delta = b - a).
    grasps   match the runs' ranked grasps frame by frame (needs both as paths, with their
             verdict files beside them; False skips it).
    Returns {"frames", "scenes", "splits", "objects": [{"scene", "frame" | "name" | "model_id",
    "ap_a", "ap_b", "delta", "delta_by_cause": {cause: B's loss minus A's}}], "overall": {...,
    "bootstrap_ci95", "sign_test_p", "scenes_better", "scenes_worse", "scenes_tied"}, "grasps":
    {"available", "overall": {"matched", "changed", "gone", "new", "transitions"}, "frames"}}
    (AP and deltas in %), and "arrays": the same tables as numpy arrays, per level
    ("frames", "scenes", "splits", "objects") {"ap_a", "ap_b", "delta" (n,), "delta_by_cause"
    (n, 5) in the order of "causes"}, and "transition_matrix" (5, 6): A's state (rows, in the
    order of "states") to B's, the last column A's grasps without a match.
    Runs over different datasets, cameras, frames or top-K raise graspscope.Error naming the
    difference.
    """
    with _Call(None, {"a", "b", "resamples", "seed", "grasps"}):
        ta, na = _results_text(a, "a")
        tb, nb = _results_text(b, "b")
        files = not isinstance(a, dict) and not isinstance(b, dict)
        out = _json.loads(_c._compare(ta, na, tb, nb, resamples, seed, files, bool(grasps)))
    import numpy as _np

    causes = ["collision", "empty", "no_contact", "no_force_closure", "unfilled"]
    arrays = {"causes": causes}
    for level in ("frames", "scenes", "splits", "objects"):
        rows = out[level]
        arrays[level] = {
            "ap_a": _np.array([r["ap_a"] for r in rows], dtype=_np.float64),
            "ap_b": _np.array([r["ap_b"] for r in rows], dtype=_np.float64),
            "delta": _np.array([r["delta"] for r in rows], dtype=_np.float64),
            "delta_by_cause": _np.array([[r["delta_by_cause"][c] for c in causes] for r in rows],
                                        dtype=_np.float64).reshape(len(rows), len(causes)),
        }
    states = ["success", "collision", "empty", "no_contact", "no_force_closure"]
    arrays["states"] = states
    g = out["grasps"]
    if g["available"]:
        t = g["overall"]["transitions"]
        arrays["transition_matrix"] = _np.array(
            [[t[f + "->" + u] for u in states + ["gone"]] for f in states], dtype=_np.int64)
    out["arrays"] = arrays
    return out


def explain(dataset, dump, *, scene, frame, row, camera="kinect", top=50, max_width=0.1,
            output=None, width=960, height=720):
    """Why one grasp of a dump scored what it did (`graspscope explain`).

    dataset  a GraspNet-layout root; dump: a dump folder or the frame's .npy.
    scene, frame, row: the grasp (row of the frame's dump file).
    output   also draw it in 3D into this PNG (width x height).
    Returns the CLI's --json dict: "rank", "object", "stage", "outcome", "nms"
    (suppressed_by), "collision" (counts and hits), "inner_points", "contacts" and "normals"
    (2 x 3), "friction" (per mu), "min_mu" (None when no mu closes it), "ap_contribution",
    "ap_lost", "loss_cause", ...; the evaluator's values bit for bit.
    """
    with _Call(None, {"scene", "frame", "row", "camera", "top", "max_width", "output", "width",
                      "height"}):
        return _json.loads(_c._explain(_path(dataset, "dataset"), _path(dump, "dump"), camera,
                                       int(scene), int(frame), int(row), int(top),
                                       float(max_width), _optional_path(output, "output"),
                                       int(width), int(height)))


def label_object(mesh, dataset, id, *, scale=1.0, spacing=0.005, sdf_dim=100, name=None):
    """Your own mesh as a GraspNet-1Billion model (`graspscope label-object`).

    mesh     .obj, .ply or .stl, in metres (scale=0.001 for millimetres).
    dataset  root to write models/NNN/ and grasp_label/NNN_labels.npz into (created).
    id       the model id NNN, 0-999.
    Writes textured.obj, nontextured.ply, textured.sdf and the grasp labels, graded by dex-net's
    force closure on the written SDF (as graspnetAPI's evaluator grades); resumes an interrupted
    run. Returns {"triangles", "label_points", "extent" (m), "labelled" (False: already there),
    "seconds", "repair": {"degenerate", "duplicates", "welded", "unused", "components",
    "watertight"}}.
    """
    with _Call(None, {"id", "scale", "spacing", "sdf_dim", "name"}):
        return _c._label_object(_path(mesh, "mesh"), _path(dataset, "dataset"), int(id),
                                float(scale), float(spacing), int(sdf_dim),
                                "" if name is None else str(name))


def import_capture(color, depth, intrinsics, dataset, scene, *, depth_scale=None,
                   camera="realsense", camera_poses=None, workspace_height=0.4):
    """Your own RGB-D capture as one camera of a GraspNet scene (`graspscope import-capture`).

    color, depth  one path each, or lists of paths (a sequence), in the same order: 8-bit
                  colour PNGs; 16-bit depth PNGs or (H, W) .npy arrays.
    intrinsics    .json (fx, fy, cx, cy, or a 3x3 "K"), a GraspNet meta .mat or a camK .npy.
    depth_scale   depth units per metre (1000: millimetres); None: the intrinsics file's
                  factor_depth, else 1000.
    camera_poses  an (N, 4, 4) .npy of camera-to-world poses, needed for N > 1 frames.
    Writes scenes/scene_NNNN/<camera>/ whole or not at all: rgb/, depth/ (uint16 mm), meta/,
    workspace_mask/, camK.npy, camera_poses.npy, cam0_wrt_table.npy (the support plane's table
    frame). Returns {"camera_dir", "frames", "size", "intrinsics", "depth_scale",
    "camera_height", "plane_normal", "plane_inliers", "table_extent", "mask_fraction",
    "out_of_range", "warnings", "seconds"}.
    """
    def paths(value, keyword):
        if isinstance(value, (str, _os.PathLike)):
            return [_path(value, keyword)]
        if not isinstance(value, (list, tuple)):
            raise Error("%s= must be a path or a list of paths, not %s" % (keyword,
                                                                        type(value).__name__))
        return [_path(v, keyword) for v in value]

    with _Call(None, {"color", "depth", "intrinsics", "dataset", "scene", "depth_scale", "camera",
                      "camera_poses", "workspace_height"}):
        return _c._import_capture(paths(color, "color"), paths(depth, "depth"),
                                  _path(intrinsics, "intrinsics"),
                                  None if depth_scale is None else float(depth_scale),
                                  _path(dataset, "dataset"), int(scene), str(camera),
                                  _optional_path(camera_poses, "camera_poses"),
                                  float(workspace_height))


def annotate_scene(dataset, scene=0, camera="realsense", *, actions):
    """Pose objects from models/ on a captured scene (`graspscope annotate-scene --script`).

    actions  a list of dicts, each one action: {"add": {"model": 3, "pixel": [u, v]}} (or a
             "pose": 16 numbers, model -> camera, row by row), {"select": 0},
             {"slide": [dx, dy]}, {"turn": degrees}, {"move": {"rotation_deg": [x, y, z],
             "shift": [x, y, z]}}, {"set_pose": [...]}, {"snap": True}, {"frame": 2},
             {"refine_frame": True}, {"remove": True}, {"undo": True}, {"redo": True},
             {"write_scene": True} or {"write_scene": {"collision_labels": False}}.
    Every action is checked before the first one runs; each change is autosaved to
    scenes/scene_NNNN/<camera>/pose_annotation.json. Returns one line per action saying what
    it did (a snap's fitness and RMSE, what write_scene wrote and flagged).
    """
    import json as _json
    if isinstance(actions, (str, bytes, dict)):
        raise Error("actions= must be a list of actions (dicts), not %s" % type(actions).__name__)
    try:
        text = _json.dumps(list(actions))
    except (TypeError, ValueError) as e:
        raise Error("actions= must hold JSON-like dicts: %s" % e) from None
    with _Call(None, {"scene", "camera"}):
        return _c._annotate_scene(_path(dataset, "dataset"), int(scene), str(camera), text)


def detect(input, model="default", *, points=15000, seed=0, collision=False, as_sampled=False,
           uniform_seeds=False, scene=0, frame=0, camera="kinect", threads=None):
    """GSNet on an input (`graspscope detect`, LibTorch on the CPU).

    input    an INPUT path (a dataset frame gives the network GraspNet's masked cloud, as in
             training), a Frame or an (N, 3) array (metres, camera frame).
    model    weights from graspscope train, a graspness_implementation checkpoint (.tar) or
             'default' (the shipped small model).
    points   sampled from the cloud (1024..200000); seed: of that sampling.
    Returns GSNet's end_points as numpy arrays under their names (point_clouds (1,N,3),
    objectness_score (1,2,N), graspness_score (1,N), xyz_graspable (1,M,3), view_score
    (1,M,300), grasp_top_view_inds (1,M), grasp_score_pred and grasp_width_pred (1,M,12,4)),
    'grasps' (K, 17) float64 (pred_decode; collided ones dropped with collision=True) and
    'info'. With no graspable point M = 0 and K = 0: the arrays are empty, not missing.
    np.savez(path, **d) without 'info' gives a bundle render(bundle=path) reads.
    """
    with _Call(threads, {"model", "points", "seed", "collision", "as_sampled", "uniform_seeds",
                         "scene", "frame", "camera"}):
        return _c.detect(_as_input(input), _path(model, "model"), points, seed, collision,
                         as_sampled, uniform_seeds, scene, frame, camera)


for _f in (set_log_level, load_frame, cloud, read_png, write_png, render_flags, render, nms,
           collide, labels_to_grasps, graspness, evaluate, compare, explain, label_object, import_capture, annotate_scene,
           detect):
    _f.__module__ = __name__
