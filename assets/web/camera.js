// graspscope serve: the window's camera in the browser. A line-for-line port of
// engine/camera/view_spec.cpp (worldToCamera, cameraToClip) and the turntable, pan and zoom of
// engine/interaction/camera_controller.cpp, so a view reached here saves and renders headless
// exactly as in the window (`render --view`).

const kTurntableRadiansPerWidth = Math.PI;
const kMaxElevationDeg = 89.0;
const kZoomFactorPerStep = 0.85;
const kMinDistance = 1e-6, kMaxDistance = 1e6;

const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => Math.hypot(a[0], a[1], a[2]);
const normalized = (a) => { const n = norm(a); return n > 0 ? scale(a, 1 / n) : a; };
// Eigen's unitOrthogonal: a unit vector orthogonal to v.
function unitOrthogonal(v) {
  if (Math.abs(v[0]) > Math.abs(v[2]) || Math.abs(v[1]) > Math.abs(v[2])) {
    const n = Math.hypot(v[0], v[1]);
    return [-v[1] / n, v[0] / n, 0];
  }
  const n = Math.hypot(v[1], v[2]);
  return [0, -v[2] / n, v[1] / n];
}
// Rodrigues: v turned by `angle` about the unit `axis`.
function rotateAbout(v, axis, angle) {
  const c = Math.cos(angle), s = Math.sin(angle);
  return add(add(scale(v, c), scale(cross(axis, v), s)), scale(axis, dot(axis, v) * (1 - c)));
}

/** The intrinsics a view projects with (its own, or from its vertical field of view). */
export function effectiveIntrinsics(view) {
  if (view.intrinsics) return view.intrinsics;
  const f = 0.5 * view.height / Math.tan(0.5 * view.fov_y_deg * Math.PI / 180);
  return { fx: f, fy: f, cx: 0.5 * view.width - 0.5, cy: 0.5 * view.height - 0.5 };
}

/** World to camera (OpenCV axes), rows x, y, z and the translation. */
export function worldToCamera(view) {
  const z = normalized(sub(view.target, view.eye));
  let x = cross(z, view.up);
  if (norm(x) < 1e-9) x = unitOrthogonal(z);
  x = normalized(x);
  const y = cross(z, x);
  return { x, y, z, t: [-dot(x, view.eye), -dot(y, view.eye), -dot(z, view.eye)] };
}

/** cameraToClip · worldToCamera as a column-major Float32Array (what the shaders take). */
export function viewProjection(view) {
  const k = effectiveIntrinsics(view);
  const w = view.width, h = view.height, n = view.near, f = view.far;
  const p = [[2 * k.fx / w, 0, 2 * (k.cx + 0.5) / w - 1, 0],
             [0, -2 * k.fy / h, 1 - 2 * (k.cy + 0.5) / h, 0],
             [0, 0, (f + n) / (f - n), -2 * f * n / (f - n)],
             [0, 0, 1, 0]];
  const m = worldToCamera(view);
  const r = [[...m.x, m.t[0]], [...m.y, m.t[1]], [...m.z, m.t[2]], [0, 0, 0, 1]];
  const out = new Float32Array(16);
  for (let row = 0; row < 4; ++row)
    for (let col = 0; col < 4; ++col) {
      let s = 0;
      for (let i = 0; i < 4; ++i) s += p[row][i] * r[i][col];
      out[col * 4 + row] = s;
    }
  return out;
}

/** An orbiting camera, as CameraController: `rot` holds the camera's right, down and forward
 *  axes in world coordinates. Every operation returns a new camera. */
export class Camera {
  static fromView(view, worldUp) {
    const c = new Camera();
    const m = worldToCamera(view);
    c.rot = [m.x, m.y, m.z];
    c.target = view.target.slice();
    c.distance = norm(sub(view.target, view.eye));
    c.worldUp = normalized(worldUp);
    c.fovYDeg = view.fov_y_deg;
    c.intrinsics = view.intrinsics ? { ...view.intrinsics } : null;
    c.width = view.width; c.height = view.height;
    c.zNear = view.near; c.zFar = view.far;
    c.sceneCenter = [0, 0, 0]; c.sceneRadius = 0;
    return c;
  }
  clone() {
    const c = Object.assign(new Camera(), this);
    c.rot = this.rot.map((a) => a.slice());
    c.target = this.target.slice();
    c.intrinsics = this.intrinsics ? { ...this.intrinsics } : null;
    return c;
  }
  right() { return this.rot[0]; }
  down() { return this.rot[1]; }
  forward() { return this.rot[2]; }
  eye() { return sub(this.target, scale(this.forward(), this.distance)); }
  intrinsicsNow() {
    return effectiveIntrinsics({ intrinsics: this.intrinsics, fov_y_deg: this.fovYDeg,
                                 width: this.width, height: this.height });
  }
  /** The view spec, with `up` the camera's −y and near/far around the scene sphere. */
  toView() {
    const v = { eye: this.eye(), target: this.target.slice(), up: scale(this.down(), -1),
                fov_y_deg: this.fovYDeg, width: this.width, height: this.height,
                near: this.zNear, far: this.zFar };
    if (this.intrinsics) v.intrinsics = { ...this.intrinsics };
    if (this.sceneRadius > 0) {
      const zc = dot(sub(this.sceneCenter, v.eye), this.forward());
      v.far = Math.max(zc + 1.5 * this.sceneRadius, 3 * this.sceneRadius);
      v.near = Math.max(zc - 1.5 * this.sceneRadius, v.far * 1e-4);
    }
    return v;
  }
  withScene(center, radius) { const c = this.clone(); c.sceneCenter = center; c.sceneRadius = radius; return c; }
  pointAtDepth(pixel, depth) {
    const k = this.intrinsicsNow();
    const cam = [(pixel[0] - k.cx) / k.fx, (pixel[1] - k.cy) / k.fy, 1];
    const [x, y, z] = this.rot;
    return add(this.eye(), scale(add(add(scale(x, cam[0]), scale(y, cam[1])), scale(z, cam[2])), depth));
  }
  asFieldOfView() {
    const c = this.clone();
    if (!this.intrinsics) return c;
    c.fovYDeg = 2 * Math.atan(0.5 * this.height / this.intrinsics.fy) * 180 / Math.PI;
    c.intrinsics = null;
    return c;
  }
  placed(world, pixel, depth) {
    const c = this.clone();
    const eye = sub(world, sub(this.pointAtDepth(pixel, depth), this.eye()));
    c.target = add(eye, scale(this.forward(), this.distance));
    return c;
  }
  withoutIntrinsics() {
    if (!this.intrinsics) return this.clone();
    const fov = this.asFieldOfView();
    const k = fov.intrinsicsNow();
    const centre = [k.cx, k.cy];
    return fov.placed(this.pointAtDepth(centre, this.distance), centre, this.distance);
  }
  /** Turntable: yaw about the world up, pitch within ±89°, never a roll. */
  rotate(from, to) {
    const c = this.withoutIntrinsics();
    const delta = [to[0] - from[0], to[1] - from[1]];
    const up = normalized(c.worldUp), f = c.forward();
    let right = cross(f, up);
    if (norm(right) < 1e-9) right = sub(c.right(), scale(up, dot(c.right(), up)));
    if (norm(right) < 1e-12) right = unitOrthogonal(up);
    right = normalized(right);
    const heading = cross(up, right);
    const e0 = Math.asin(Math.min(1, Math.max(-1, -dot(f, up))));
    const limit = kMaxElevationDeg * Math.PI / 180;
    const e1 = Math.min(Math.max(e0 + kTurntableRadiansPerWidth * delta[1] / c.width,
                                 Math.min(e0, -limit)), Math.max(e0, limit));
    const yaw = -kTurntableRadiansPerWidth * delta[0] / c.width;
    const newRight = rotateAbout(right, up, yaw);
    const newForward = normalized(sub(scale(rotateAbout(heading, up, yaw), Math.cos(e1)),
                                      scale(up, Math.sin(e1))));
    c.rot = [newRight, cross(newForward, newRight), newForward];
    return c;
  }
  /** What lies at the target's depth follows the cursor. */
  pan(delta) {
    const k = this.intrinsicsNow();
    const c = this.clone();
    const shift = [-delta[0] * this.distance / k.fx, -delta[1] * this.distance / k.fy];
    c.target = add(c.target, add(scale(this.rot[0], shift[0]), scale(this.rot[1], shift[1])));
    return c;
  }
  /** Wheel zoom keeping the focal-plane point under the cursor fixed. */
  zoomToCursor(steps, pixel) {
    const anchor = this.pointAtDepth(pixel, this.distance);
    const c = this.asFieldOfView();
    c.distance = Math.min(Math.max(this.distance * Math.pow(kZoomFactorPerStep, steps), kMinDistance),
                          kMaxDistance);
    return c.placed(anchor, pixel, c.distance);
  }
  /** Double-click pivot: `point` becomes the target, the viewing direction kept. */
  orbitAround(point) {
    const c = this.asFieldOfView();
    const depth = dot(sub(point, this.eye()), this.forward());
    if (depth > kMinDistance) c.distance = Math.min(depth, kMaxDistance);
    c.target = point.slice();
    return c;
  }
  /** The same camera at another picture size, fitted as fitView (engine/camera/view_spec.h)
   *  does: one scale for pinhole intrinsics, centred, so pixels stay square. */
  resize(width, height) {
    const c = this.clone();
    if (width <= 0 || height <= 0) return c;
    if (c.intrinsics) {
      const s = Math.min(width / this.width, height / this.height);
      c.intrinsics = { fx: c.intrinsics.fx * s, fy: c.intrinsics.fy * s,
                       cx: (c.intrinsics.cx + 0.5) * s - 0.5 + 0.5 * (width - s * this.width),
                       cy: (c.intrinsics.cy + 0.5) * s - 0.5 + 0.5 * (height - s * this.height) };
    }
    c.width = width; c.height = height;
    return c;
  }
}
