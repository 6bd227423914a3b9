// graspscope serve: the inspectors of the page, drawn from the server's inspection JSON (the
// window's SeedInspection and GraspInspection): a seed's 300 approach views with the chosen
// view's 12 angles × 4 depths, and a grasp's verdict rows with its annotation.

const el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
};

function colour(table, t) {
  const i = Math.max(0, Math.min(255, Math.round(t * 255)));
  return `rgb(${[0, 1, 2].map((c) => Math.round(255 * table[3 * i + c])).join(",")})`;
}

// The view sphere as the current camera sees it: each approach direction (cloud coordinates)
// turned into the camera, front views over back ones; the best view ringed, the chosen one
// filled white. A click chooses the nearest front view.
function landscapeCanvas(sphere, camera, table, chosen, onChoose) {
  const size = 220, r = 0.44 * size, c = size / 2;
  const canvas = el("canvas", { class: "landscape", width: size, height: size,
                                "data-title": sphere.title });
  const g = canvas.getContext("2d");
  const placed = [];
  for (let i = 0; i < sphere.values.length; ++i) {
    const d = sphere.views.slice(3 * i, 3 * i + 3);
    const x = camera.rot[0][0] * d[0] + camera.rot[0][1] * d[1] + camera.rot[0][2] * d[2];
    const y = camera.rot[1][0] * d[0] + camera.rot[1][1] * d[1] + camera.rot[1][2] * d[2];
    const z = camera.rot[2][0] * d[0] + camera.rot[2][1] * d[1] + camera.rot[2][2] * d[2];
    // An approach direction points into the object: the views facing the eye have z > 0.
    placed.push({ i, px: c + r * x, py: c + r * y, front: z > 0, z });
  }
  placed.sort((a, b) => a.z - b.z);
  g.strokeStyle = "#44444e";
  g.beginPath(); g.arc(c, c, r + 6, 0, 2 * Math.PI); g.stroke();
  for (const p of placed) {
    g.globalAlpha = p.front ? 1 : 0.25;
    g.fillStyle = colour(table, sphere.values[p.i]);
    g.beginPath(); g.arc(p.px, p.py, 5, 0, 2 * Math.PI); g.fill();
    if (p.i === sphere.best) { g.strokeStyle = "#ffffff"; g.lineWidth = 2; g.stroke(); }
    if (p.i === chosen) { g.fillStyle = "#ffffff"; g.beginPath(); g.arc(p.px, p.py, 2.5, 0, 2 * Math.PI); g.fill(); }
  }
  g.globalAlpha = 1;
  canvas.addEventListener("click", (e) => {
    const b = canvas.getBoundingClientRect();
    const x = e.clientX - b.left, y = e.clientY - b.top;
    let best = null, bestD = 100;
    for (const p of placed) {
      const dd = (p.px - x) ** 2 + (p.py - y) ** 2;
      if (p.front && dd < bestD) { best = p; bestD = dd; }
    }
    if (best) onChoose(best.i);
  });
  return canvas;
}

function angleDepthTable(t) {
  const table = el("table", { class: "grid", "data-view": String(t.view) });
  table.append(el("tr", {}, el("th", {}, "angle"), ...[1, 2, 3, 4].map((d) => el("th", {}, `d${d}`))));
  for (let a = 0; a < 12; ++a) {
    const row = el("tr", {}, el("th", {}, `${a * 15}°`));
    for (let d = 0; d < 4; ++d) {
      const k = a * 4 + d, s = t.score[k], w = t.width[k];
      const none = t.score_is_friction ? !(s > 0) : false;
      const text = none ? "–" : `${s.toFixed(t.score_is_friction ? 1 : 2)} / ${(w * 1000).toFixed(0)}`;
      const cell = el("td", { class: none ? "none" : "" }, text);
      if (t.has_collision && t.collision[k]) { cell.style.textDecoration = "line-through"; cell.title = "collides"; }
      row.append(cell);
    }
    table.append(row);
  }
  return el("div", {}, el("div", { class: "muted" },
    `${t.title}: ${t.score_is_friction ? "μ (lower is better, – none)" : "score"} / width mm`), table);
}

/** Shows a seed inspection; `onChoose(view)` asks the server for that view's table. */
export function showSeed(root, seed, camera, table, onChoose) {
  root.replaceChildren();
  const p = seed.position.map((v) => v.toFixed(3)).join(", ");
  root.append(el("div", {}, el("b", {}, `point ${seed.point}`), ` at (${p}) m`));
  const fields = Object.entries(seed.fields || {});
  if (fields.length) {
    const table = el("table", { class: "grid", id: "point-fields" });
    for (const [name, v] of fields)
      table.append(el("tr", {}, el("th", {}, name), el("td", {}, v === null ? "NaN" : Number(v).toPrecision(4))));
    root.append(table);
  }
  for (const [sphere, note] of [[seed.ground_truth, seed.ground_truth_note], [seed.predicted, seed.predicted_note]]) {
    if (sphere) {
      root.append(el("h2", {}, `${sphere.title}: best view ${sphere.best}`));
      root.append(landscapeCanvas(sphere, camera, table, seed.chosen_view, onChoose));
    }
    if (note) root.append(el("div", { class: "muted" }, note));
  }
  if (seed.chosen_view >= 0) root.append(el("h2", {}, `view ${seed.chosen_view}`));
  for (const t of [seed.ground_truth_table, seed.predicted_table]) if (t) root.append(angleDepthTable(t));
}

/** Shows a grasp inspection with its verdict rows and the annotation controls. */
export function showGrasp(root, grasp, annotations, reasons, onAnnotate) {
  root.replaceChildren();
  root.append(el("div", {}, el("b", {}, `grasp row ${grasp.row}`),
    ` score ${grasp.score.toFixed(3)}, width ${(grasp.width * 1000).toFixed(1)} mm, depth ${(grasp.depth * 1000).toFixed(0)} mm`));
  const rows = el("div", { class: "verdicts" });
  for (const [what, verdict] of grasp.verdicts) rows.append(el("div", {}, el("b", {}, `${what}: `), verdict));
  root.append(rows);
  root.append(el("h2", {}, "Annotation"));
  const current = grasp.annotation;
  root.append(el("div", { class: "muted", id: "annotation-current" },
    current ? `marked ${current.verdict}${current.reason && current.reason !== "none" ? " (" + current.reason + ")" : ""}${current.note ? ": " + current.note : ""}`
            : "not annotated"));
  const reason = el("select", { id: "annotation-reason" });
  for (const [key, label] of reasons) reason.append(el("option", { value: key }, label));
  const note = el("input", { id: "annotation-note", type: "text", placeholder: "note" });
  const go = (verdict) => onAnnotate({ verdict, reason: verdict === "bad" && reason.value !== "none" ? reason.value : null,
                                      note: note.value });
  root.append(el("div", { class: "row" },
    el("button", { class: "good", id: "annotate-good", title: "good grasp (G)", onclick: () => go("good") }, "Good"),
    el("button", { class: "bad", id: "annotate-bad", title: "bad grasp (X)", onclick: () => go("bad") }, "Bad"),
    el("button", { id: "annotate-clear", onclick: () => go("unset") }, "Clear")));
  root.append(el("label", {}, "reason ", reason), note);
  if (annotations.sidecar) root.append(el("div", { class: "muted" }, `saved to ${annotations.sidecar}`));
}
