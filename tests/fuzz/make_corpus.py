#!/usr/bin/env python3
"""Writes the seed corpus of every fuzz harness into tests/fuzz/corpus/<harness>/: small valid
files (plus a few near-misses) in each format graspscope reads. Standard library only, so it
runs on a bare Debian; the output is checked in, this script says how it was made.

    tests/fuzz/make_corpus.py [DATASET_ROOT]   (a synthetic dataset for meta.mat seeds)

The one seed made elsewhere is weights/graspscope_header.pt, graspscope's own weight format:
torch's archive writer makes it (tests/fuzz/make_weights_seed.cpp, built in build-fuzz).
"""
import io, json, os, pickle, struct, sys, zipfile, zlib

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus")


def put(harness, name, data):
    d = os.path.join(OUT, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def npy(descr, shape, payload, fortran=False, version=1):
    header = "{'descr': '%s', 'fortran_order': %s, 'shape': (%s), }" % (
        descr, "True" if fortran else "False",
        "".join("%d," % s for s in shape) if len(shape) == 1 else ", ".join(map(str, shape)))
    pre = 10 if version == 1 else 12
    pad = 64 - (pre + len(header) + 1) % 64
    header = header + " " * pad + "\n"
    size = struct.pack("<H", len(header)) if version == 1 else struct.pack("<I", len(header))
    return b"\x93NUMPY" + bytes([version, 0]) + size + header.encode() + payload


def floats(fmt, values):
    return struct.pack(fmt % len(values), *values)


def grasp_rows(n):
    rows = []
    for i in range(n):
        rows += [0.8 - 0.1 * i, 0.05, 0.02, 0.02, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.01 * i, 0, 0.5, i]
    return rows


def npz(members, compress):
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED if compress else zipfile.ZIP_STORED) as z:
        for name, data in members:
            z.writestr(name + ".npy", data)
    return buf.getvalue()


def png(width, height, bit_depth, color_type, rows, palette=None):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    raw = b"".join(b"\x00" + r for r in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth,
                                                           color_type, 0, 0, 0))
    if palette:
        out += chunk(b"PLTE", palette)
    return out + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def main():
    # npy: dtypes, byte orders, Fortran order, a version-2 header, a 0-d and an empty array.
    put("npy", "f4_3x3.npy", npy("<f4", (3, 3), floats("<%df", [i * 0.5 for i in range(9)])))
    put("npy", "f8_2x17.npy", npy("<f8", (2, 17), floats("<%dd", grasp_rows(2))))
    put("npy", "u1_4.npy", npy("|u1", (4,), bytes([0, 1, 2, 255])))
    put("npy", "b1_3.npy", npy("|b1", (3,), bytes([1, 0, 1])))
    put("npy", "i8_be_2x2.npy", npy(">i8", (2, 2), struct.pack(">4q", 1, -2, 3, -4)))
    put("npy", "u2_fortran_2x3.npy", npy("<u2", (2, 3), struct.pack("<6H", *range(6)), True))
    put("npy", "f4_v2.npy", npy("<f4", (2,), floats("<%df", [1.5, -2.0]), version=2))
    put("npy", "f8_scalar.npy", npy("<f8", (), floats("<%dd", [3.25])))
    put("npy", "i4_0x3.npy", npy("<i4", (0, 3), b""))
    # GraspGroup rows as graspnetAPI saves them (float64 and float32).
    put("grasp_group", "two_f8.npy", npy("<f8", (2, 17), floats("<%dd", grasp_rows(2))))
    put("grasp_group", "three_f4.npy", npy("<f4", (3, 17), floats("<%df", grasp_rows(3))))
    put("grasp_group", "empty.npy", npy("<f8", (0, 17), b""))
    # npz: stored and deflated archives.
    members = [("a", npy("<f4", (2, 3), floats("<%df", range(6)))),
               ("b", npy("<i8", (3,), struct.pack("<3q", 7, 8, 9)))]
    put("npz", "stored.npz", npz(members, False))
    put("npz", "deflated.npz", npz(members, True))
    # Prediction bundles: GSNet's end_points with a batch dimension, N = 8, M = 2.
    n, m = 8, 2
    pts = [0.01 * i for i in range(n * 3)]
    bundle = [
        ("point_clouds", npy("<f4", (1, n, 3), floats("<%df", pts))),
        ("objectness_score", npy("<f4", (1, 2, n), floats("<%df", [0.1 * i for i in range(2 * n)]))),
        ("graspness_score", npy("<f4", (1, n), floats("<%df", [0.05 * i for i in range(n)]))),
        ("xyz_graspable", npy("<f4", (1, m, 3), floats("<%df", pts[:m * 3]))),
        ("view_score", npy("<f4", (1, m, 300), floats("<%df", [0.001 * i for i in range(m * 300)]))),
        ("grasp_top_view_inds", npy("<i8", (1, m), struct.pack("<2q", 3, 299))),
        ("grasp_score_pred", npy("<f4", (1, m, 12, 4), floats("<%df", [0.01] * (m * 48)))),
        ("grasp_width_pred", npy("<f4", (1, m, 12, 4), floats("<%df", [0.5] * (m * 48)))),
        ("grasps", npy("<f4", (m, 17), floats("<%df", grasp_rows(m)))),
    ]
    put("bundle", "full.npz", npz(bundle, True))
    put("bundle", "points_only.npz", npz(bundle[:3], False))
    # PNG: the kinds the frame loader meets (colour, 16-bit depth, 8-bit label, palette, alpha).
    put("png", "rgb8.png", png(4, 3, 8, 2, [bytes(range(r * 12, r * 12 + 12)) for r in range(3)]))
    put("png", "gray16.png", png(4, 3, 16, 0, [struct.pack(">4H", *(600 + r * 4 + c for c in range(4)))
                                              for r in range(3)]))
    put("png", "gray8_label.png", png(4, 3, 8, 0, [bytes([0, 1, 4, 17])] * 3))
    put("png", "palette.png", png(2, 2, 8, 3, [bytes([0, 1]), bytes([1, 0])], b"\x00\x00\x00\xff\x00\x00"))
    put("png", "rgba8.png", png(2, 2, 8, 6, [bytes(8), bytes(range(8))]))
    # PLY: ASCII and binary, with colours and normals.
    put("ply", "ascii.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
        "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nend_header\n0 0 0.5 255 0 0\n0.1 0 0.5 0 255 0\n0 0.1 0.6 0 0 255\n")
    body = b"".join(struct.pack("<6f", 0.01 * i, 0, 0.5, 0, 0, -1) for i in range(4))
    put("ply", "binary_normals.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 4\n"
        b"property float x\nproperty float y\nproperty float z\nproperty float nx\n"
        b"property float ny\nproperty float nz\nend_header\n" + body)
    # PCD: ASCII and binary.
    head = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
            "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA %s\n")
    put("pcd", "ascii.pcd", head % "ascii" + "0 0 0.5\n0.1 0 0.5\n0 0.1 0.6\n")
    put("pcd", "binary.pcd", (head % "binary").encode() + floats("<%df", [0, 0, 0.5, 0.1, 0, 0.5, 0, 0.1, 0.6]))
    # View specs and view states.
    put("view_json", "spec.json", json.dumps({"eye": [0.3, -0.4, 0.2], "target": [0, 0, 0.05],
                                              "up": [0, 0, 1], "fov_deg": 45}))
    put("view_json", "sensor.json", '{"view": "sensor"}')
    # Annotation sidecars (the format of io/annotation/annotation_sidecar.h).
    row = grasp_rows(1)
    put("annotation", "empty.json", '{"format": "graspscope-annotations", "version": 1, "point_count": 10}')
    put("annotation", "grasp_and_runs.json", json.dumps({
        "format": "graspscope-annotations", "version": 1, "point_count": 10,
        "grasps": [{"index": 1, "grasp": row, "verdict": "good"}],
        "point_labels": {"encoding": "runs", "runs": [[2, 3, 1], [5, 5, 2]]}}))
    # Replay scripts: every action kind once.
    put("replay", "all_actions.json", """{"version": 1, "actions": [
    {"set": {"color": "graspness", "nms": true, "top": 10}},
    {"click": [10, 20]}, {"double_click": [10, 20]}, {"move": [1, 2]},
    {"drag": {"from": [0, 0], "to": [10, 0], "steps": 5, "button": "right"}},
    {"scroll": {"at": [5, 5], "steps": -1.5}}, {"key": "next_frame"},
    {"tool": {"name": "paint", "label": "not_graspable", "radius": 9}}, {"tool": "inspect"},
    {"verdict": {"verdict": "bad", "reason": "collides_with_table", "note": "n"}},
    {"choose_view": 17}, {"frame": 1}, {"camera": "realsense"}, {"navigation": "arcball"},
    {"ui": false}, {"save_view": "v.json"}, {"screenshot": "s.png"}, {"export_grasps": true},
    {"export_labels": true}, {"undo": true}, {"redo": true}, {"wait": 3}, {"quit": true}]}""")
    # dex-net SDF: dims, origin, cell size, then x-fastest values.
    vals = "\n".join("%.4f" % (0.01 * ((i % 3) - 1)) for i in range(27))
    put("sdf", "grid3.sdf", "3 3 3\n-0.01 -0.01 -0.01\n0.01\n" + vals + "\n")
    # Camera intrinsics (import-capture): fx/fy/cx/cy, a K of rows, OpenCV's matrix object.
    put("intrinsics", "fx_fy.json", '{"fx": 631.5, "fy": 631.2, "cx": 638.4, "cy": 366.5, '
        '"width": 1280, "height": 720, "depth_scale": 1000}\n')
    put("intrinsics", "k_rows.json", '{"K": [[631.5, 0, 638.4], [0, 631.2, 366.5], [0, 0, 1]]}\n')
    put("intrinsics", "opencv.json", '{"camera_matrix": {"rows": 3, "cols": 3, "data": '
        '[600, 0, 320, 0, 600, 240, 0, 0, 1]}}\n')
    # Gripper specs and OBJ meshes.
    with open(os.path.join(HERE, "..", "..", "assets", "grippers", "graspnet.json")) as f:
        put("gripper_spec", "graspnet.json", f.read())
    cube = "".join("v %d %d %d\n" % (x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1))
    faces = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    put("obj", "cube_quads.obj", cube + "".join("f %d %d %d %d\n" % f for f in faces))
    put("obj", "tri_vt_vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1\n")
    # meta.mat seeds come from a synthetic dataset (graspscope writes them with matio).
    if len(sys.argv) > 1:
        meta = os.path.join(sys.argv[1], "scenes", "scene_0000", "kinect", "meta", "0000.mat")
        with open(meta, "rb") as f:
            put("mat", "synthetic_meta.mat", f.read())
    weights()


def weights():
    """A minimal torch.save zip: {'epoch': 3, 'model_state_dict': OrderedDict(w = float32 (2, 2))}.
    The pickle (protocol 2) is written opcode by opcode: it names torch's classes, and torch is
    not needed to make it."""
    def text(value):
        b = value.encode()
        return b"X" + struct.pack("<I", len(b)) + b

    def glob(module, name):
        return b"c" + module.encode() + b"\n" + name.encode() + b"\n"

    ordered = glob("collections", "OrderedDict") + b")R"
    tensor = (glob("torch._utils", "_rebuild_tensor_v2") + b"(" +
              b"(" + text("storage") + glob("torch", "FloatStorage") + text("0") + text("cpu") +
              b"K\x04tQ" + b"K\x00" + b"(K\x02K\x02t" + b"(K\x02K\x01t" + b"\x89" + ordered +
              b"tR")
    data = (b"\x80\x02}(" + text("epoch") + b"K\x03" + text("model_state_dict") + ordered +
            b"(" + text("w") + tensor + b"u" + b"u.")
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_STORED) as z:
        z.writestr("archive/data.pkl", data)
        z.writestr("archive/data/0", floats("<%df", [1, 2, 3, 4]))
        z.writestr("archive/version", "3\n")
    put("weights", "tiny_checkpoint.tar", out.getvalue())


if __name__ == "__main__":
    main()
