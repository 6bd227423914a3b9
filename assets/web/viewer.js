// graspscope serve: the page. The server composes every picture (the window's controller, as a
// remote panel) and this page draws it with WebGL2 and navigates on its own side; each request
// carries this tab's whole state (camera, display settings, frame), so tabs stay independent.

import { Camera, effectiveIntrinsics, worldToCamera } from "/static/camera.js";
import { GlScene, decodeCloud, decodeField } from "/static/glscene.js";
import { showSeed, showGrasp } from "/static/inspector.js";
import { pickGrasp, pickPoint } from "/static/picking.js";
import { FrameLoop } from "/static/frame_loop.js";
import { buildSettings } from "/static/settings_panel.js";

const $ = (id) => document.getElementById(id);
const canvas = $("scene");

const tab = {
  scene: null, picture: null, view: null, camera: null, opening: null,
  display: null, frame: null, cloud: null, generation: null, field: null, visibility: null,
  moves: 0, busy: 0, inspection: null,  // the camera's motion and frames: frame_loop.js
  stats: { firstPictureMs: null, frames: [] },
};
window.graspscope = tab;  // for tests and the curious: the state of this tab

function status(text, error = false) {
  $("status").textContent = text || "";
  $("status").className = error ? "error" : "";
}

async function call(path, body) {
  const r = await fetch(path, { method: "POST", credentials: "same-origin",
                                headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  const text = await r.text();
  let json = null;
  try { json = JSON.parse(text); } catch (e) { /* a view file is text */ }
  if (!r.ok) {
    const err = new Error(json && json.error ? json.error : `${path}: HTTP ${r.status}`);
    err.status = r.status; err.body = json;
    throw err;
  }
  return json ?? text;
}

async function binary(url) {
  const r = await fetch(url, { credentials: "same-origin" });
  if (!r.ok) {
    const err = new Error(`${url}: HTTP ${r.status}`);
    err.status = r.status;
    throw err;
  }
  return r.arrayBuffer();
}

function canvasSize() {
  const dpr = window.devicePixelRatio || 1;
  const b = canvas.getBoundingClientRect();
  return [Math.max(16, Math.round(b.width * dpr)), Math.max(16, Math.round(b.height * dpr))];
}

/** This tab's state as the server applies it. */
function state(extra = {}) {
  const s = { display: tab.display, frame: tab.frame, ...extra };
  if (tab.view) s.view = tab.view;
  else s.size = canvasSize();
  return s;
}

function sceneSphere(cloud) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  const p = cloud.positions;
  for (let i = 0; i < p.length; i += 3) {
    if (p[i] !== p[i]) continue;  // NaN
    for (let k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], p[i + k]); hi[k] = Math.max(hi[k], p[i + k]); }
  }
  if (!(lo[0] <= hi[0])) return { center: [0, 0, 0], radius: 0 };
  const center = [0, 1, 2].map((k) => 0.5 * (lo[k] + hi[k]));
  return { center, radius: 0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) };
}

/** The cloud of a generation, fetched once (the opening asks before WebGL is up). */
function cloudOf(generation) {
  if (!tab.cloudFetch || tab.cloudFetch.generation !== generation)
    tab.cloudFetch = { generation, cloud: binary(`/api/cloud?generation=${generation}`).then(decodeCloud) };
  return tab.cloudFetch.cloud;
}

/** Brings the buffers a picture needs (cloud once per frame, a field once per colouring). */
async function adopt(picture, movesAtRequest) {
  let pointsChanged = false;
  if (picture.generation !== tab.generation) {
    tab.cloud = await cloudOf(picture.generation);
    tab.generation = picture.generation;
    tab.fields = new Map();
    tab.sphere = sceneSphere(tab.cloud);
    pointsChanged = true;
  }
  const name = picture.point_style.field;
  if (name && !tab.fields.has(name))
    tab.fields.set(name, decodeField(await binary(`/api/field?generation=${picture.generation}&name=${encodeURIComponent(name)}`)));
  const field = name ? tab.fields.get(name) : null;
  let visibility = tab.visibilityMask;
  if (picture.visibility !== tab.visibility) {
    visibility = picture.visibility
      ? new Uint8Array(await binary(`/api/visibility?key=${encodeURIComponent(picture.visibility)}`)) : null;
    tab.visibility = picture.visibility;
    tab.visibilityMask = visibility;
    pointsChanged = true;
  }
  if (field !== tab.field) pointsChanged = true;
  tab.field = field;
  if (pointsChanged) tab.scene.setPoints(tab.cloud, field, visibility);
  tab.scene.setGrippers(picture.grippers);
  tab.scene.setOverlay(picture.overlay);
  tab.picture = picture;
  tab.display = picture.display;
  if (picture.model.dataset) tab.frame = { frame: picture.model.frame, camera: picture.model.camera };
  // The server's copy of the camera (its JSON rounding) is what Save view and render use: take
  // it, unless the camera moved while this picture was on its way.
  if (!tab.camera || movesAtRequest === tab.moves) {
    tab.view = picture.view;
    tab.camera = Camera.fromView(picture.view, picture.world_up).withScene(tab.sphere.center, tab.sphere.radius);
    if (!tab.opening) tab.opening = picture.view;
  }
  showLegends(picture.legends);
  showPanels(picture);
  // The server's answer for a camera at rest often changes nothing drawn (its view is ours,
  // rounded to the JSON's digits): then the picture on the canvas stands.
  const drawn = JSON.stringify([picture.point_style, picture.grippers, picture.overlay, picture.background]);
  if (pointsChanged || drawn !== tab.drawnKey || !tab.drawnExact) redraw();
  tab.drawnKey = drawn;
}

async function refresh(extra = {}, path = "/api/picture") {
  tab.busy++;
  try {
    for (let attempt = 0; ; ++attempt) {
      try {
        const moves = tab.moves;
        const answer = await call(path, state(extra));
        const picture = answer.picture ?? answer;
        await adopt(picture, moves);
        return answer;
      } catch (e) {
        // Another tab changed the frame between our picture and its buffers: ask again.
        if (e.status === 409 && path === "/api/picture" && attempt < 3) continue;
        throw e;
      }
    }
  } finally {
    tab.busy--;
  }
}

function showLegends(legends) {
  const box = $("legends");
  box.replaceChildren();
  const dpr = window.devicePixelRatio || 1;
  for (const l of legends || []) {
    const img = new Image();
    img.src = l.png;
    Object.assign(img.style, { left: `${l.x / dpr}px`, top: `${l.y / dpr}px`,
                               width: `${l.width / dpr}px`, height: `${l.height / dpr}px` });
    box.append(img);
  }
}

function showPanels(p) {
  const m = p.model;
  $("title").textContent = m.title;
  const color = $("color-select");
  color.replaceChildren();
  for (const f of m.fields) {
    const o = new Option(f.label, f.name, false, f.name === m.color);
    o.disabled = !f.available;
    if (f.why) o.title = f.why;
    color.append(o);
  }
  if (tab.settingsPanel) tab.settingsPanel.update(p.display);
  $("grasp-counts").textContent = m.grasps
    ? `${m.grasps_shown} shown of ${m.grasps} (${m.grasps_after_nms} after NMS)` + (m.grasps_notice ? `\n${m.grasps_notice}` : "")
    : m.grasps_notice || "no grasps (--grasps)";
  $("frame-section").hidden = !m.dataset;
  if (m.dataset) {
    $("frame-number").value = m.frame;
    $("frame-number").max = m.frame_count - 1;
    $("frame-count").textContent = `of ${m.frame_count}`;
    const cams = $("camera-select");
    cams.replaceChildren(...m.cameras.map((c) => new Option(c, c, false, c === m.camera)));
  }
  const a = p.annotations;
  $("annotation-status").textContent = a.sidecar
    ? `${a.good} good, ${a.bad} bad grasps${a.saved ? "" : " (not saved yet)"}${a.error ? ": " + a.error : ""}`
    : "this input has nowhere to keep annotations";
  if (m.status) status(m.status);
  const where = new URLSearchParams();
  if (m.dataset) { where.set("scene", m.scene); where.set("frame", m.frame); where.set("camera", m.camera); }
  history.replaceState(null, "", "/" + (where.toString() ? "#" + where.toString() : ""));
}

// The frames: moving subsets while the camera moves, the exact picture at rest (frame_loop.js);
// at rest in a new place the server resolves what depends on the view (the automatic point
// size, the landscape's discs), as the window's composer does every frame.
const loop = new FrameLoop(tab, $("stats"), () => {
  if (tab.picture && JSON.stringify(tab.view) !== JSON.stringify(tab.picture.view) && !tab.busy)
    refresh().catch(fail);
});
const redraw = () => loop.redraw();
const moveCamera = (camera) => loop.moveCamera(camera);
tab.moveCamera = moveCamera;
/** The camera stopped (a drag ended): the exact picture now, not after the rest delay. */
tab.release = () => loop.release();

function fail(e) {
  console.error(e);
  status(e.message || String(e), true);
}

// Display settings: the control changes one key of this tab's display and asks again.
function setDisplay(key, value) {
  const d = { ...tab.display };
  if (value === null || value === "" || Number.isNaN(value)) delete d[key];
  else d[key] = value;
  tab.display = d;
  refresh().catch(fail);
}

/** What a click at `pixel` (picture pixels) inspects: {grasp: row}, {point: index} or null.
 *  Grippers first, as in the window: they are drawn over the points they hold. */
function pickAt(pixel) {
  const hitGrasp = pickGrasp(tab.picture.grippers, tab.view, pixel);
  if (hitGrasp !== null) return { grasp: tab.picture.grippers.rows[hitGrasp] };
  const point = pickPoint(tab.cloud, tab.visibilityMask, tab.view, pixel);
  return point !== null ? { point } : null;
}
tab.pickAt = pickAt;
/** Where a world point lands in the picture (pixels), for tests and tools. */
tab.projectToPixel = (p) => {
  const m = worldToCamera(tab.view), k = effectiveIntrinsics(tab.view);
  const c = [0, 1, 2].map((r) => { const a = [m.x, m.y, m.z][r]; return a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + m.t[r]; });
  return [k.fx * c[0] / c[2] + k.cx, k.fy * c[1] / c[2] + k.cy];
};

async function inspectAt(pixel) {
  const ask = pickAt(pixel);
  if (ask) await inspect(ask);
}

async function inspect(ask) {
  const answer = await refresh(ask, "/api/inspect");
  tab.inspection = answer;
  showInspection();
}

function showInspection() {
  const a = tab.inspection || {};
  $("inspector-empty").hidden = !!(a.seed || a.grasp);
  $("seed-view").hidden = !a.seed;
  $("grasp-view").hidden = !a.grasp;
  if (a.seed)
    showSeed($("seed-view"), a.seed, tab.camera,
             tab.picture.overlay ? tab.picture.overlay.colormap.table : a.colormap, (v) => inspect({ choose_view: v }).catch(fail));
  if (a.grasp)
    showGrasp($("grasp-view"), a.grasp, tab.picture.annotations, tab.picture.bad_reasons, (choice) =>
      annotate(a.grasp.row, choice).catch(fail));
}

async function annotate(row, choice) {
  try {
    // What this tab knows of the grasp: the server refuses the edit if another tab changed it.
    const seen = tab.inspection && tab.inspection.grasp && tab.inspection.grasp.row === row
      ? tab.inspection.grasp.annotation ?? null : null;
    const answer = await refresh({ grasp: row, revision: tab.picture.annotations.revision, seen, ...choice },
                                 "/api/annotate");
    tab.inspection = answer;
    showInspection();
    status(`grasp ${row}: ${choice.verdict} (saved)`);
  } catch (e) {
    if (e.status === 409) {
      // Never overwrite what another tab wrote: show it, then let the user decide again.
      status(e.message, true);
      await inspect({ grasp: row });
      return;
    }
    throw e;
  }
}

async function saveView() {
  const text = await call("/api/view", state());
  const url = URL.createObjectURL(new Blob([typeof text === "string" ? text : JSON.stringify(text, null, 2)],
                                           { type: "application/json" }));
  const a = document.createElement("a");
  a.href = url; a.download = "view.json";
  document.body.append(a); a.click(); a.remove();
  URL.revokeObjectURL(url);
  tab.savedView = text;
  status("saved view.json: `graspscope render INPUT --view view.json -o view.png` draws this picture");
}

function switchFrame(frame, camera) {
  if (!tab.picture || !tab.picture.model.dataset) return;
  const m = tab.picture.model;
  if (frame < 0 || frame >= m.frame_count) return status(`frame ${frame} is outside 0..${m.frame_count - 1}`, true);
  tab.frame = { frame, camera: camera ?? m.camera };
  tab.inspection = null;
  showInspection();
  refresh().catch(fail);
}

function pixelOf(e) {
  const b = canvas.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
  return [(e.clientX - b.left) * dpr, (e.clientY - b.top) * dpr];
}

function brushAt(e) {
  const brush = $("brush");
  if (!tab.painting || !e) {
    if (brush.style.display !== "none") brush.style.display = "none";  // no style change per move
    return;
  }
  const b = canvas.getBoundingClientRect(), r = Number($("paint-radius").value) / (window.devicePixelRatio || 1);
  Object.assign(brush.style, { display: "block", left: `${e.clientX - b.left - r}px`, top: `${e.clientY - b.top - r}px`,
                               width: `${2 * r}px`, height: `${2 * r}px` });
}

function setPainting(on) {
  tab.painting = on;
  $("paint-mode").checked = on;
  $("stage").classList.toggle("painting", on);
  if (!on) brushAt(null);
  status(on ? "painting: drag over points to label them (B stops)" : "");
}

async function edit(ask, done) {
  try {
    const answer = await refresh({ revision: tab.picture.annotations.revision, ...ask }, "/api/annotate");
    if (answer.grasp) { tab.inspection = answer; showInspection(); }
    status(done ? done(answer) : answer.status || "saved");
  } catch (e) {
    if (e.status === 409) {
      // Never overwrite what another tab wrote: show what is there now, let the user decide.
      status(e.message, true);
      await refresh();
      return;
    }
    throw e;
  }
}

function wireInput() {
  let press = null, lastClick = { at: -1e9, pixel: [0, 0] };
  canvas.addEventListener("contextmenu", (e) => e.preventDefault());
  canvas.addEventListener("mousedown", (e) => {
    canvas.focus();
    const at = pixelOf(e);
    press = { at, last: at, pan: e.button !== 0 || e.shiftKey, dragged: false,
              paint: tab.painting && e.button === 0 && !e.shiftKey, stroke: [at] };
  });
  window.addEventListener("mousemove", (e) => {
    if (e.target === canvas || press) brushAt(e);
    if (!press || !tab.camera) return;
    const p = pixelOf(e);
    if (Math.hypot(p[0] - press.at[0], p[1] - press.at[1]) > 3) press.dragged = true;
    if (press.paint) { press.stroke.push(p); return; }
    if (!press.dragged) return;
    const cam = press.pan ? tab.camera.pan([p[0] - press.last[0], p[1] - press.last[1]])
                          : tab.camera.rotate(press.last, p);
    press.last = p;
    moveCamera(cam);
  });
  window.addEventListener("mouseup", (e) => {
    const p = press;
    press = null;
    if (!p || !tab.picture) return;
    if (p.paint) {
      const label = Number($("paint-label").value), radius = Number($("paint-radius").value);
      edit({ paint: { label, radius, pixels: p.stroke } }).catch(fail);
      return;
    }
    if (p.dragged) return tab.release();
    if (e.button !== 0) return;
    const now = performance.now();
    if (now - lastClick.at < 400 && Math.hypot(p.at[0] - lastClick.pixel[0], p.at[1] - lastClick.pixel[1]) < 8) {
      // Double click: orbit the point under the cursor, as in the window.
      lastClick.at = -1e9;
      const point = pickPoint(tab.cloud, tab.visibilityMask, tab.view, p.at);
      if (point !== null) {
        const q = tab.cloud.positions;
        moveCamera(tab.camera.orbitAround([q[3 * point], q[3 * point + 1], q[3 * point + 2]]));
      }
      return;
    }
    lastClick = { at: now, pixel: p.at };
    inspectAt(p.at).catch(fail);
  });
  canvas.addEventListener("mouseleave", () => brushAt(null));
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    if (!tab.camera) return;
    moveCamera(tab.camera.zoomToCursor(-e.deltaY / 100, pixelOf(e)));
  }, { passive: false });
  document.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement ||
        e.target instanceof HTMLTextAreaElement || e.metaKey || e.altKey) return;
    const m = tab.picture && tab.picture.model;
    const key = e.key.toLowerCase();
    if (e.ctrlKey) {
      if (key === "z" && tab.picture) edit({ undo: true }).catch(fail);
      else if (key === "y" && tab.picture) edit({ redo: true }).catch(fail);
      else return;
    } else if (key === "r" && tab.opening) {
      moveCamera(Camera.fromView(tab.opening, tab.picture.world_up).withScene(tab.sphere.center, tab.sphere.radius));
      tab.view = tab.opening;
    } else if (key === "s" && tab.picture && tab.picture.sensor_view) {
      moveCamera(Camera.fromView(tab.picture.sensor_view, tab.picture.world_up).withScene(tab.sphere.center, tab.sphere.radius));
      tab.view = tab.picture.sensor_view;
    } else if (key === "n" && m) switchFrame(m.frame + 1);
    else if (key === "p" && m) switchFrame(m.frame - 1);
    else if (key === "b") setPainting(!tab.painting);
    else if (["0", "1", "2", "3"].includes(key)) { $("paint-label").value = key; if (!tab.painting) setPainting(true); }
    else if (key === "h") document.body.classList.toggle("bare");
    else if (key === "escape") { tab.inspection = null; showInspection(); setPainting(false); }
    else if ((key === "g" || key === "x") && tab.inspection && tab.inspection.grasp)
      annotate(tab.inspection.grasp.row, { verdict: key === "g" ? "good" : "bad", reason: null, note: "" }).catch(fail);
    else return;
    e.preventDefault();
  });
  $("paint-mode").addEventListener("change", (e) => setPainting(e.target.checked));
  $("undo").addEventListener("click", () => edit({ undo: true }).catch(fail));
  $("redo").addEventListener("click", () => edit({ redo: true }).catch(fail));
  $("sensor-view").addEventListener("click", () => document.dispatchEvent(new KeyboardEvent("keydown", { key: "s" })));
  $("bookmark").addEventListener("click", () => {
    tab.bookmarks = tab.bookmarks || [];
    const name = `view ${tab.bookmarks.length + 1}`;
    tab.bookmarks.push({ name, view: tab.view });
    $("bookmarks").append(new Option(name, String(tab.bookmarks.length - 1)));
    status(`bookmarked the camera as '${name}'`);
  });
  $("bookmarks").addEventListener("change", (e) => {
    const b = tab.bookmarks && tab.bookmarks[Number(e.target.value)];
    e.target.value = "";
    if (!b) return;
    moveCamera(Camera.fromView(b.view, tab.picture.world_up).resize(tab.view.width, tab.view.height)
      .withScene(tab.sphere.center, tab.sphere.radius));
  });
  $("color-select").addEventListener("change", (e) => setDisplay("color", e.target.value));
  $("prev-frame").addEventListener("click", () => switchFrame(tab.picture.model.frame - 1));
  $("next-frame").addEventListener("click", () => switchFrame(tab.picture.model.frame + 1));
  $("frame-number").addEventListener("change", (e) => switchFrame(Number(e.target.value)));
  $("camera-select").addEventListener("change", (e) => switchFrame(tab.picture.model.frame, e.target.value));
  $("reset-camera").addEventListener("click", () => document.dispatchEvent(new KeyboardEvent("keydown", { key: "r" })));
  $("save-view").addEventListener("click", () => saveView().catch(fail));
  new ResizeObserver(() => {
    const [w, h] = canvasSize();
    canvas.width = w; canvas.height = h;
    if (tab.camera && (w !== tab.view.width || h !== tab.view.height)) {
      tab.camera = tab.camera.resize(w, h);
      tab.view = tab.camera.toView();
      refresh().catch(fail);  // the grippers' thickness follows the picture size
    }
  }).observe(canvas);
}

/** Where the URL points (#scene=S&frame=F&camera=C&grasp=R&point=I): report and compare pages
 *  link here; the token stays out of the address bar once the cookie holds it. */
function linkedPlace() {
  const h = new URLSearchParams(location.hash.slice(1));
  const num = (k) => (h.has(k) && h.get(k) !== "" && Number.isInteger(Number(h.get(k))) ? Number(h.get(k)) : null);
  return { scene: num("scene"), frame: num("frame"), camera: h.get("camera"), grasp: num("grasp"), point: num("point") };
}

async function main() {
  const t0 = performance.now();
  const [w, h] = canvasSize();
  canvas.width = w; canvas.height = h;
  const place = linkedPlace();
  if (place.frame !== null) tab.frame = { frame: place.frame, camera: place.camera || "kinect" };
  try {
    // The picture is asked for first: the server composes it while the shaders compile here.
    const opening = call("/api/picture", state());
    opening.then((p) => cloudOf(p.generation)).catch(() => {});  // its cloud on the way, too
    const [scene, table] = await Promise.all([GlScene.create(canvas), fetch("/api/settings").then((r) => r.json())]);
    tab.stats.shadersMs = performance.now() - t0;
    tab.scene = scene;
    tab.settingsPanel = buildSettings($("settings"), table, setDisplay);
    $("paint-label").replaceChildren(...table.point_labels.map(([v, name]) => new Option(`${v}: ${name}`, String(v), false, v === 1)));
    wireInput();
    const picture = await opening;
    tab.stats.pictureMs = performance.now() - t0;
    await adopt(picture, tab.moves);
    tab.stats.buffersMs = performance.now() - t0;
    await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
    tab.stats.firstPictureMs = performance.now() - t0;
    tab.stats.sinceNavigationMs = performance.now();  // from the navigation's start
    tab.ready = true;
    $("loading").hidden = true;
    const m = tab.picture.model;
    if (place.scene !== null && m.dataset && place.scene !== m.scene)
      status(`this link is for scene ${place.scene}; this server shows scene ${m.scene} (serve ROOT --scene ${place.scene})`, true);
    else if (place.grasp !== null) await inspect({ grasp: place.grasp });
    else if (place.point !== null) await inspect({ point: place.point });
  } catch (e) {
    $("loading").textContent = "";
    fail(e);
  }
}

main();
