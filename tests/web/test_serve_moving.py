"""graspscope serve while the camera moves, in headless Chromium: the page's moving budget is
the window's (level_of_detail.js against engine/scene/level_of_detail's own cases), its subsets
are even, a slow moving frame is still a moving one (no exact picture, no server round trip in
the middle of a drag), and the drag's end draws every point at once."""
import pytest

from serve_browser import Server, synthetic_dataset, wait

# engine/scene/level_of_detail_test.cpp's cases: (budget, points, frame ms, limits) -> budget.
ENGINE_CASES = [
    (60000, 513688, 0.0, 60000), (60000, 513688, -1.0, 60000), (60000, 513688, 16.0, 60000),
    (60000, 513688, 32.0, 45000), (5000, 513688, 1000.0, 4000), (50000, 513688, 1.0, 60000),
    (20000, 513688, 8.0, 25000),
]

# A drag of `ms` through the page's own mouse handlers, about 60 events a second (timer tasks,
# as a mouse's events arrive); calls back with the page's frames and /api requests meanwhile.
DRAG = """
const done = arguments[arguments.length - 1], ms = arguments[0], t = window.graspscope;
const canvas = document.getElementById('scene'), b = canvas.getBoundingClientRect();
const y = b.top + 0.5 * b.height, x0 = b.left + 0.3 * b.width;
const send = (target, type, x) => target.dispatchEvent(new MouseEvent(type, {
  clientX: x, clientY: y, button: 0, buttons: type === 'mouseup' ? 0 : 1, bubbles: true }));
// Each request with how long before it the last mouse event was sent.
const asked = [], fetch0 = window.fetch;
let lastSent = performance.now();
window.fetch = (...a) => { asked.push([String(a[0]), performance.now() - lastSent]); return fetch0(...a); };
send(canvas, 'mousedown', x0);
const start = performance.now();
let x = x0, n = 0;
const tick = () => {
  if (performance.now() - start >= ms) {
    const during = asked.slice();
    send(window, 'mouseup', x);
    window.fetch = fetch0;
    const frames = t.stats.frames.filter((f) => f.at >= start);
    return done({ frames, during, budget: t.movingBudget, count: t.cloud.count });
  }
  x += 4;
  send(window, 'mousemove', x);
  lastSent = performance.now();
  setTimeout(tick, Math.max(0, start + (1000 / 60) * ++n - performance.now()));
};
setTimeout(tick, 16);
"""


@pytest.fixture(scope="module")
def served():
    ds, grasps = synthetic_dataset("serve_moving")
    with Server(ds, "--grasps", grasps) as s:
        yield s


def test_the_moving_budget_is_the_windows(page):
    got = page.execute_async_script("""
        const done = arguments[arguments.length - 1];
        import('/static/level_of_detail.js').then((m) => done(arguments[0].map(([b, n, ms]) =>
          m.nextPointBudget(b, n, ms, { min: 4000, max: 60000, targetMs: 16 }))));""", ENGINE_CASES)
    assert got == [c[3] for c in ENGINE_CASES]
    # A budget above the cloud counts as the cloud: one slow frame thins a 20k cloud to 3/4.
    assert page.execute_async_script("""
        const done = arguments[arguments.length - 1];
        import('/static/level_of_detail.js').then((m) =>
          done(m.nextPointBudget(60000, 20000, 32, { min: 4000, max: 60000, targetMs: 16 })));""") == 15000


def test_every_prefix_of_the_progressive_order_is_even(page):
    counts = page.execute_async_script("""
        const done = arguments[arguments.length - 1];
        import('/static/level_of_detail.js').then((m) => {
          const n = 513688, order = m.progressiveOrder(n), seen = new Uint8Array(n);
          for (const i of order) seen[i]++;
          // Of the first n/16, how many fall into each sixteenth of the cloud's order.
          const bins = new Array(16).fill(0);
          for (let k = 0; k < n / 16; ++k) bins[Math.floor(order[k] * 16 / n)]++;
          done({ permutation: order.length === n && seen.every((c) => c === 1), bins });
        });""")
    assert counts["permutation"]
    expected = 513688 / 16 / 16
    assert all(abs(c - expected) <= 0.05 * expected for c in counts["bins"]), counts["bins"]


def test_a_slow_frame_inside_a_drag_stays_a_moving_one(page):
    r = page.execute_async_script("""
        const done = arguments[arguments.length - 1], t = window.graspscope;
        const from = t.stats.frames.length ? t.stats.frames[t.stats.frames.length - 1].at : 0;
        t.moveCamera(t.camera.rotate([400, 300], [430, 300]));
        const until = performance.now() + 80;  // the main thread busy past the rest delay
        while (performance.now() < until) {}
        t.moveCamera(t.camera.rotate([430, 300], [460, 300]));
        requestAnimationFrame(() => setTimeout(() => {
          const frames = t.stats.frames.filter((f) => f.at > from);
          done({ first: frames[0], count: t.cloud.count });
        }, 0));""")
    assert r["first"]["moving"], r
    assert r["first"]["points"] < r["count"], r
    wait(page, "const t = window.graspscope; return t.drawnExact && t.busy === 0", what="the exact picture")
    last = page.execute_script("const f = window.graspscope.stats.frames; return f[f.length - 1]")
    assert not last["moving"] and last["points"] == r["count"]


def test_a_drag_draws_subsets_then_every_point_and_asks_the_server_only_at_rest(page):
    r = page.execute_async_script(DRAG, 2000)
    moving = [f for f in r["frames"] if f["moving"]]
    assert moving, r["frames"]  # a loaded machine (CTest in parallel) may draw only a few
    assert all(f["points"] < r["count"] for f in moving)
    # The exact picture and the server's re-resolved view wait for the camera to stop: a drag
    # asks the server nothing unless its events paused for the rest delay (a loaded machine
    # can delay them); the old page took any 30 fps frame for a rest and asked every few frames.
    early = [(u, ms) for u, ms in r["during"] if u.startswith("/api/") and ms < 30]
    assert not early, r["during"]
    if len(moving) >= 2:  # the second moving frame of a drag is the first one timed
        assert any(f["ms"] is not None for f in moving), "no moving frame was timed"
    assert 4000 <= r["budget"] <= r["count"]
    wait(page, "const t = window.graspscope; return t.drawnExact && t.busy === 0", what="the exact picture")
    last = page.execute_script("const f = window.graspscope.stats.frames; return f[f.length - 1]")
    assert not last["moving"] and last["points"] == r["count"]
