#!/usr/bin/env python3
"""GSNet's predicted point graspness next to the ground truth, on one dataset frame.

    PYTHONPATH=build/python python3 examples/gsnet_vs_truth.py DATASET_ROOT -o side_by_side.png

DATASET_ROOT is in the GraspNet-1Billion layout (a real one, or `graspscope synth --out DIR`).
GSNet runs in-process (graspscope.detect, LibTorch on the CPU) with --model (default: the small
model shipped in assets/models/, trained on synthetic scenes), or its end_points come from a
file you dumped in your own test loop (--end-points B.npz: np.savez(path, **end_points) after
`end_points = net(batch)`, the keys of GSNet's end_points). Both pictures show the same points
(the network's input) from the same fitted camera, with one colour range [0, 1], so the panels
compare pixel by pixel: ground truth | prediction | prediction - ground truth.
"""
import argparse
import os
import sys
import tempfile

import numpy as np

import graspscope


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    p.add_argument("dataset", help="dataset root in the GraspNet layout")
    p.add_argument("--scene", type=int, default=0)
    p.add_argument("--frame", type=int, default=0)
    p.add_argument("--camera", default="kinect")
    p.add_argument("--model", default="default", help="GSNet weights (default: the shipped one)")
    p.add_argument("--end-points", help="GSNet end_points dumped with np.savez (skips detect)")
    p.add_argument("--width", type=int, default=800, help="width of each panel (pixels)")
    p.add_argument("--point-size", type=float, default=4, help="point disc diameter (pixels)")
    p.add_argument("-o", "--output", default="gsnet_vs_truth.png")
    a = p.parse_args()
    where = dict(scene=a.scene, frame=a.frame, camera=a.camera)

    with tempfile.TemporaryDirectory() as tmp:
        if a.end_points:
            bundle = a.end_points
        else:
            end_points = graspscope.detect(a.dataset, model=a.model, **where)
            info = end_points.pop("info")
            print("GSNet (%s, %s): %d graspable points, %d grasps, backbone %.0f ms"
                  % (info["width"], info["format"], info["graspable"],
                     len(end_points.get("grasps", [])), info["ms"]["backbone"]))
            # What a researcher's test loop would dump: GSNet's end_points as numpy arrays.
            # The grasps stay out: this picture is about point graspness, not grippers.
            end_points.pop("grasps", None)
            bundle = os.path.join(tmp, "end_points.npz")
            np.savez(bundle, **end_points)

        # One camera for all panels: 'fit' frames the objects, the legend sits at the right.
        # The objects only (the table is label 0), framed whole; the network sees ~15k sampled
        # points, so larger discs keep their surfaces closed.
        common = dict(bundle=bundle, view="fit", width=a.width, range=(0, 1),
                      background="white", point_size=a.point_size, hide_background=True,
                      **where)
        truth = graspscope.render(a.dataset, color="graspness", colormap="viridis", **common)
        pred = graspscope.render(a.dataset, color="graspness_pred", colormap="viridis", **common)
        common["range"] = (-1, 1)
        error = graspscope.render(a.dataset, color="error", colormap="coolwarm", **common)

    gap = np.full((truth.shape[0], 16, 3), 255, np.uint8)
    picture = np.concatenate([truth, gap, pred, gap, error], axis=1)
    graspscope.write_png(a.output, picture)
    frame = graspscope.load_frame(a.dataset, graspness=True, **where)
    gt = frame.fields["graspness"]
    print("wrote %s (%dx%d): ground truth | GSNet | GSNet - ground truth; GT graspness over %d "
          "masked points, mean %.3f" % (a.output, picture.shape[1], picture.shape[0], len(gt),
                                        gt.mean()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
