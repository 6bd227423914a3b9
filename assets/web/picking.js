// graspscope serve: picking in the page, a port of engine/interaction/picking.cpp (pickPoint,
// pointsInBrush, pickGrasp) on the very view the picture was drawn with, so a click picks what
// the same click picks in the window.

import { effectiveIntrinsics, worldToCamera } from "/static/camera.js";

/** kPickRadiusPx of the window's controller. */
export const kPickRadiusPx = 5.0;
/** kBrushDepthTolerance: 2 % of the depth. */
const kBrushDepthTolerance = 0.02;

function projector(view) {
  const m = worldToCamera(view), k = effectiveIntrinsics(view);
  return {
    camera: (x, y, z) => [m.x[0] * x + m.x[1] * y + m.x[2] * z + m.t[0],
                          m.y[0] * x + m.y[1] * y + m.y[2] * z + m.t[1],
                          m.z[0] * x + m.z[1] * y + m.z[2] * z + m.t[2]],
    pixel: (c) => [k.fx * c[0] / c[2] + k.cx, k.fy * c[1] / c[2] + k.cy],
    inDepthRange: (z) => z >= view.near && z <= view.far,
    m, k,
  };
}

/** The points a brush at `pixel` paints (pointsInBrush): visible points within `radius` not
 *  hidden behind a nearer point of their own 3 × 3 pixel neighbourhood; increasing indices. */
export function pointsInBrush(cloud, visibility, view, pixel, radius) {
  const proj = projector(view), p = cloud.positions;
  const gather = radius + 1.5;
  const candidates = [];
  for (let i = 0, n = cloud.count; i < n; ++i) {
    if (visibility && !visibility[i]) continue;
    const x = p[3 * i];
    if (x !== x) continue;
    const cam = proj.camera(x, p[3 * i + 1], p[3 * i + 2]);
    if (!proj.inDepthRange(cam[2]) || !(cam[2] > 0)) continue;
    const px = proj.pixel(cam);
    const d = Math.hypot(px[0] - pixel[0], px[1] - pixel[1]);
    if (!(d <= gather)) continue;
    const u = Math.round(px[0]), v = Math.round(px[1]);
    if (u < 0 || v < 0 || u >= view.width || v >= view.height) continue;
    candidates.push({ index: i, u, v, depth: cam[2], inBrush: d <= radius, distance: d });
  }
  const r = Math.ceil(gather) + 1, x0 = Math.round(pixel[0]) - r, y0 = Math.round(pixel[1]) - r;
  const side = 2 * r + 1, nearest = new Float64Array(side * side).fill(Infinity);
  for (const c of candidates) {
    const x = c.u - x0, y = c.v - y0;
    if (x >= 0 && y >= 0 && x < side && y < side) nearest[y * side + x] = Math.min(nearest[y * side + x], c.depth);
  }
  const out = [];
  for (const c of candidates) {
    if (!c.inBrush) continue;
    const x = c.u - x0, y = c.v - y0;
    let front = c.depth;
    for (let dy = -1; dy <= 1; ++dy)
      for (let dx = -1; dx <= 1; ++dx)
        if (x + dx >= 0 && y + dy >= 0 && x + dx < side && y + dy < side)
          front = Math.min(front, nearest[(y + dy) * side + (x + dx)]);
    if (c.depth <= front * (1 + kBrushDepthTolerance)) out.push(c);
  }
  return out;
}

/** The point a click at `pixel` picks (pickPoint): of the brush's points, the one projecting
 *  nearest the cursor; ties to the smaller depth, then the smaller index. */
export function pickPoint(cloud, visibility, view, pixel, radius = kPickRadiusPx) {
  let best = null;
  for (const c of pointsInBrush(cloud, visibility, view, pixel, radius)) {
    if (!best || c.distance < best.distance || (c.distance === best.distance &&
        (c.depth < best.depth || (c.depth === best.depth && c.index < best.index)))) best = c;
  }
  return best ? best.index : null;
}

// Möller–Trumbore, two-sided: the distance along the ray, or −1 for a miss.
function intersect(origin, dir, v0, v1, v2) {
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const e1 = sub(v1, v0), e2 = sub(v2, v0), pv = cross(dir, e2), det = dot(e1, pv);
  if (Math.abs(det) < 1e-300) return -1;
  const inv = 1 / det, tv = sub(origin, v0), u = dot(tv, pv) * inv;
  if (u < 0 || u > 1) return -1;
  const qv = cross(tv, e1), v = dot(dir, qv) * inv;
  if (v < 0 || u + v > 1) return -1;
  return dot(e2, qv) * inv;
}

/** The place (in the picture's gripper list) of the gripper a click picks (pickGrasp): the
 *  nearest ray hit on the gripper's triangles, else the grasp point or gripper vertex nearest
 *  the cursor within `radius`; ties to the smaller index. */
export function pickGrasp(grippers, view, pixel, radius = kPickRadiusPx) {
  if (!grippers) return null;
  const proj = projector(view), k = proj.k, m = proj.m;
  const cam = [(pixel[0] - k.cx) / k.fx, (pixel[1] - k.cy) / k.fy, 1];
  let dir = [0, 1, 2].map((c) => m.x[c] * cam[0] + m.y[c] * cam[1] + m.z[c] * cam[2]);
  const len = Math.hypot(...dir);
  dir = dir.map((c) => c / len);
  const depthPerT = m.z[0] * dir[0] + m.z[1] * dir[1] + m.z[2] * dir[2];
  const t = grippers.pick_template, n = t.length / 9;
  let hit = null, hitT = Infinity, near = null, nearPx = Infinity;
  for (let g = 0; g < grippers.count; ++g) {
    const I = grippers.instances.slice(16 * g, 16 * g + 16), w = I[12], d = I[13];
    const world = (v) => {
      const l = [0, 1, 2].map((c) => t[9 * v + c] + w * t[9 * v + 3 + c] + d * t[9 * v + 6 + c]);
      return [I[0] * l[0] + I[3] * l[1] + I[6] * l[2] + I[9], I[1] * l[0] + I[4] * l[1] + I[7] * l[2] + I[10],
              I[2] * l[0] + I[5] * l[1] + I[8] * l[2] + I[11]];
    };
    const vertices = [];
    for (let v = 0; v < n; ++v) vertices.push(world(v));
    for (let v = 0; v + 2 < n; v += 3) {
      const s = intersect(view.eye, dir, vertices[v], vertices[v + 1], vertices[v + 2]);
      if (s > 0 && s < hitT && proj.inDepthRange(s * depthPerT)) { hitT = s; hit = g; }
    }
    if (hit !== null) continue;
    for (const p of [[I[9], I[10], I[11]], ...vertices]) {
      const c = proj.camera(...p);
      if (!proj.inDepthRange(c[2]) || !(c[2] > 0)) continue;
      const px = proj.pixel(c), dd = Math.hypot(px[0] - pixel[0], px[1] - pixel[1]);
      if (dd <= radius && dd < nearPx) { nearPx = dd; near = g; }
    }
  }
  return hit !== null ? hit : near;
}
