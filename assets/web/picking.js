// graspscope serve: picking on the page, from the very view the picture was drawn with: a point
// under the cursor (the front-most within its sprite), or a gripper whose faces cover it.

import { effectiveIntrinsics, worldToCamera } from "/static/camera.js";

function projector(view) {
  const m = worldToCamera(view), k = effectiveIntrinsics(view);
  return (x, y, z) => {
    const cx = m.x[0] * x + m.x[1] * y + m.x[2] * z + m.t[0];
    const cy = m.y[0] * x + m.y[1] * y + m.y[2] * z + m.t[1];
    const cz = m.z[0] * x + m.z[1] * y + m.z[2] * z + m.t[2];
    return [k.fx * cx / cz + k.cx, k.fy * cy / cz + k.cy, cz];
  };
}

/** The index of the visible point drawn under `pixel` (front-most of those whose sprite covers
 *  it, or within 4 px), or null. */
export function pickPoint(cloud, visibility, view, pixel, pointSize) {
  const project = projector(view);
  const reach = Math.max(4, 0.5 * pointSize + 1);
  const p = cloud.positions;
  let best = null, bestDepth = Infinity, bestD2 = Infinity;
  for (let i = 0, n = cloud.count; i < n; ++i) {
    if (visibility && !visibility[i]) continue;
    const x = p[3 * i];
    if (x !== x) continue;
    const [u, v, z] = project(x, p[3 * i + 1], p[3 * i + 2]);
    if (!(z > view.near) || z > view.far) continue;
    const du = u - pixel[0], dv = v - pixel[1], d2 = du * du + dv * dv;
    if (d2 > reach * reach) continue;
    // Front-most first; among points at one depth (2 mm), the nearest to the cursor.
    if (z < bestDepth - 0.002 || (Math.abs(z - bestDepth) <= 0.002 && d2 < bestD2)) {
      best = i; bestDepth = z; bestD2 = d2;
    }
  }
  return best;
}

function inside(a, b, c, p) {
  const s = (q, r) => (r[0] - q[0]) * (p[1] - q[1]) - (r[1] - q[1]) * (p[0] - q[0]);
  const d1 = s(a, b), d2 = s(b, c), d3 = s(c, a);
  return !((d1 < 0 || d2 < 0 || d3 < 0) && (d1 > 0 || d2 > 0 || d3 > 0));
}

/** The place (in the picture's gripper list) of the gripper drawn under `pixel`, or null. */
export function pickGrasp(grippers, view, pixel) {
  if (!grippers) return null;
  const project = projector(view);
  const t = grippers.template, n = t.length / 9;
  let best = null, bestDepth = Infinity;
  for (let g = 0; g < grippers.count; ++g) {
    const I = grippers.instances.slice(16 * g, 16 * g + 16);
    const [w, d] = [I[12], I[13]];
    const corner = (v) => {
      const l = [0, 1, 2].map((c) => t[9 * v + c] + w * t[9 * v + 3 + c] + d * t[9 * v + 6 + c]);
      return project(I[0] * l[0] + I[3] * l[1] + I[6] * l[2] + I[9],
                     I[1] * l[0] + I[4] * l[1] + I[7] * l[2] + I[10],
                     I[2] * l[0] + I[5] * l[1] + I[8] * l[2] + I[11]);
    };
    for (let v = 0; v + 2 < n; v += 3) {
      const a = corner(v), b = corner(v + 1), c = corner(v + 2);
      if (!(a[2] > 0 && b[2] > 0 && c[2] > 0) || !inside(a, b, c, pixel)) continue;
      const z = (a[2] + b[2] + c[2]) / 3;
      if (z < bestDepth) { best = g; bestDepth = z; }
    }
  }
  return best;
}
