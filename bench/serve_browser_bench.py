#!/usr/bin/env python3
"""graspscope serve in headless Chromium (SwiftShader's software WebGL2) on this machine:

  first picture  the real Kinect frame (513,688 points): page opened -> first picture drawn
  orbiting       the page's own frames while the camera turns (its moving budget adapts to the
                 frame time, as the window's), and fixed subsets drawn directly
  at rest        camera stopped -> exact picture, and -> the server's re-resolved picture
  20k points     a 20,000-point cloud with 50 grippers, every point every frame

Usage: bench/serve_browser_bench.py [RUNS]   (medians of RUNS page loads, default 5)
Needs build/bin/graspscope and ../shared beside the checkout."""
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "web"))
os.environ.setdefault("GRASPSCOPE_TEST_OUTPUT_DIR", str(REPO / "build" / "test-output"))
from serve_browser import SHARED, Server, browser, synthetic_dataset, wait  # noqa: E402

RUNS = int(sys.argv[1]) if len(sys.argv) > 1 else 5

FRAME_TIMES = """
const t = window.graspscope, gl = t.scene.gl, n = arguments[0], budget = arguments[1];
let cam = t.camera; const times = [], pixel = new Uint8Array(4);
for (let i = 0; i < n; ++i) {
  cam = cam.rotate([600, 300], [606, 301]);
  const view = cam.toView(), t0 = performance.now();
  t.scene.draw(t.picture, view, budget);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);  // waits for the frame (finish() does not)
  times.push(performance.now() - t0);
}
times.sort((a, b) => a - b);
return [times[Math.floor(times.length / 2)], times[Math.floor(0.9 * (times.length - 1))]];
"""

# Frames paced by requestAnimationFrame while the camera turns, in a browser with the usual
# 60 Hz pacing: the rate a user sees (at most 60).
RAF_FPS = """
const done = arguments[arguments.length - 1], t = window.graspscope, n = arguments[0], budget = arguments[1];
let cam = t.camera, frames = 0, start = null;
const step = (now) => {
  if (start === null) start = now;
  cam = cam.rotate([600, 300], [606, 301]);
  t.scene.draw(t.picture, cam.toView(), budget);
  if (++frames === n) return done(1000 * (n - 1) / (now - start));
  requestAnimationFrame(step);
};
requestAnimationFrame(step);
"""

CLEAR_FPS = """
const done = arguments[arguments.length - 1], gl = document.getElementById('c').getContext('webgl2');
let n = 0, start = null;
const step = (now) => {
  if (start === null) start = now;
  gl.clearColor(n % 2, 0, 0, 1); gl.clear(gl.COLOR_BUFFER_BIT);
  if (++n === 240) return done(1000 * 239 / (now - start));
  requestAnimationFrame(step);
};
requestAnimationFrame(step);
"""

AT_REST = """
const done = arguments[arguments.length - 1], t = window.graspscope, release = arguments[0];
let cam = t.camera;
for (let i = 0; i < 5; ++i) { cam = cam.rotate([600, 300], [620, 302]); t.moveCamera(cam); }
t.drawnExact = false;
if (release) t.release();  // what the end of a drag does; a wheel waits for the rest delay
const stopped = performance.now();
let exact = null;
const pixel = new Uint8Array(4);
const poll = () => {
  if (exact === null && t.drawnExact) {
    t.scene.gl.readPixels(0, 0, 1, 1, t.scene.gl.RGBA, t.scene.gl.UNSIGNED_BYTE, pixel);  // drawn, not queued
    exact = performance.now() - stopped;
  }
  const now = performance.now();
  if (exact !== null && !t.busy && !t.dirty && JSON.stringify(t.view) === JSON.stringify(t.picture.view))
    return done([exact, now - stopped]);
  setTimeout(poll, 2);
};
setTimeout(poll, 2);
"""


# A left-button drag across the canvas for `seconds`: mouse events sent to the page's own
# handlers about 60 times a second from timer tasks, as the browser delivers a mouse's events
# (DevTools' Input.dispatchMouseEvent waits for a frame per event: it cannot keep 60 a second).
# Returns the rate of the page's moving frames over the second half (once its moving budget
# has settled) and the points those frames drew: median, least, most.
DRAG = """
const done = arguments[arguments.length - 1], seconds = arguments[0], t = window.graspscope;
const canvas = document.getElementById('scene'), b = canvas.getBoundingClientRect();
const x0 = b.left + 0.3 * b.width, y = b.top + 0.5 * b.height, span = 0.4 * b.width;
const send = (target, type, x) => target.dispatchEvent(new MouseEvent(type, {
  clientX: x, clientY: y, button: 0, buttons: type === 'mouseup' ? 0 : 1, bubbles: true }));
send(canvas, 'mousedown', x0);
const start = performance.now();
let x = x0, step = 6, n = 0;
const tick = () => {
  const now = performance.now();
  if (now - start >= 1000 * seconds) {
    send(window, 'mouseup', x);
    const frames = t.stats.frames.filter((f) => f.moving && f.at >= start + 500 * seconds && f.at <= now);
    const points = frames.map((f) => f.points).sort((a, b) => a - b);
    return done([1000 * (frames.length - 1) / (frames[frames.length - 1].at - frames[0].at),
                 points[points.length >> 1], points[0], points[points.length - 1]]);
  }
  x += step;
  if (x > x0 + span || x < x0) step = -step;
  send(window, 'mousemove', x);
  ++n;
  setTimeout(tick, Math.max(0, start + (1000 / 60) * n - performance.now()));
};
setTimeout(tick, 16);
"""


def drag_orbit(d, seconds):
    return d.execute_async_script(DRAG, seconds)


def print_page_orbit(m):
    fps, mid, low, high = m["page"]
    print(f"  orbiting through the page (its adaptive moving budget): {fps:.0f} fps paced by the "
          f"browser, drawing {mid:,} points (median; {low:,}-{high:,}) of {m['points']:,}")


def median(xs):
    return statistics.median(xs)


def first_pictures(server):
    wall, page = [], []
    for _ in range(RUNS):
        d = browser()
        try:
            t0 = time.perf_counter()
            d.get(server.url)
            wait(d, "return window.graspscope && window.graspscope.ready", timeout=120)
            wall.append(1000 * (time.perf_counter() - t0))
            page.append(d.execute_script("return window.graspscope.stats.sinceNavigationMs"))
        finally:
            d.quit()
    return wall, page


def moving_figures(server):
    d = browser()
    try:
        d.get(server.url)
        wait(d, "return window.graspscope && window.graspscope.ready", timeout=120)
        page = drag_orbit(d, 6)
        lod = d.execute_script(FRAME_TIMES, 60, 40000)
        full = d.execute_script(FRAME_TIMES, 20, None)
        lod_fps = d.execute_async_script(RAF_FPS, 120, 40000)
        full_fps = d.execute_async_script(RAF_FPS, 60, None)
        rests = [d.execute_async_script(AT_REST, False) for _ in range(RUNS)]
        releases = [d.execute_async_script(AT_REST, True) for _ in range(RUNS)]
        count = d.execute_script("return window.graspscope.cloud.count")
        renderer = d.execute_script(
            "const gl = window.graspscope.scene.gl, x = gl.getExtension('WEBGL_debug_renderer_info');"
            "return x ? gl.getParameter(x.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER)")
    finally:
        d.quit()
    return {"lod": lod, "full": full, "lod_fps": lod_fps, "full_fps": full_fps, "rest": rests, "release": releases, "points": count, "page": page, "gl": renderer}


def small_cloud():
    """20,000 points of the synthetic frame (every k-th, with colours) and its GT grasps."""
    ds, grasps = synthetic_dataset("serve_browser")
    sys.path.insert(0, str(REPO / "build" / "python"))
    import numpy as np
    import graspscope
    f = graspscope.load_frame(str(ds))
    k = max(1, len(f.points) // 20000)
    pts, cols = np.asarray(f.points)[::k][:20000], np.asarray(f.colors)[::k][:20000]
    out = pathlib.Path(tempfile.mkdtemp()) / "cloud20k.ply"
    with open(out, "wb") as ply:
        ply.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {len(pts)}\n"
                  "property float x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n".encode())
        rec = np.zeros(len(pts), dtype=[("p", "<f4", 3), ("c", "u1", 3)])
        rec["p"], rec["c"] = pts, cols
        ply.write(rec.tobytes())
    return out, grasps


def main():
    load = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    print(f"machine: {os.cpu_count()} CPUs; {load}")
    d = browser()
    try:
        d.get("data:text/html,<canvas id=c width=1050 height=757></canvas>")
        ceiling = d.execute_async_script(CLEAR_FPS)
    finally:
        d.quit()
    print(f"an empty WebGL2 canvas of 1050 x 757 (clear only): {ceiling:.0f} fps paced by the browser")
    real = SHARED / "data" / "graspnet-baseline"
    with Server(real) as s:
        wall, page = first_pictures(s)
        m = moving_figures(s)
    print(f"WebGL: {m['gl']}")
    print(f"real frame ({m['points']:,} points): first picture {median(wall):.0f} ms after the page "
          f"was asked for, {median(page):.0f} ms after its navigation started (medians of {RUNS}): "
          f"{', '.join(f'{w:.0f}' for w in wall)}")
    print_page_orbit(m)
    print(f"  orbiting, a fixed 40,000-point subset: {m['lod_fps']:.0f} fps paced by "
          f"the browser; one frame drawn and waited for: median {m['lod'][0]:.1f} ms, p90 {m['lod'][1]:.1f} ms")
    print(f"  orbiting with every point: {m['full_fps']:.0f} fps; one frame median {m['full'][0]:.1f} ms")
    exact = [r[0] for r in m["rest"]]
    settled = [r[1] for r in m["rest"]]
    print(f"  wheel stopped -> exact picture on the canvas {median(exact):.0f} ms, -> the server's "
          f"picture for the new view {median(settled):.0f} ms (medians of {RUNS})")
    print(f"  drag released -> exact picture on the canvas {median([r[0] for r in m['release']]):.0f} ms, "
          f"-> the server's picture {median([r[1] for r in m['release']]):.0f} ms")
    cloud, grasps = small_cloud()
    with Server(cloud, "--grasps", grasps, "--allow-far-grasps") as s:
        m = moving_figures(s)
    print(f"20k cloud ({m['points']:,} points, 50 grippers):")
    print_page_orbit(m)
    print(f"  every point every frame: "
          f"{m['full_fps']:.0f} fps paced by the browser; one frame drawn and waited for: median "
          f"{m['full'][0]:.1f} ms, p90 {m['full'][1]:.1f} ms")


if __name__ == "__main__":
    main()
