// graspscope serve: the picture in WebGL2, drawn as viewer/render/renderer.cpp and gl_backend.cpp
// draw it (same shaders, in their GLSL ES form; same state, order and uniforms), so a view here
// matches `render --view` of the view saved from here.

import { viewProjection } from "/static/camera.js";
import { kPageBudgetLimits, movingPointSize, permuted, progressiveOrder } from "/static/level_of_detail.js";

async function fetchText(url) {
  const r = await fetch(url, { credentials: "same-origin" });
  if (!r.ok) throw new Error(`${url}: ${r.status}`);
  return r.text();
}

// One program per value of a mode uniform: software WebGL (SwiftShader) runs every branch of a
// uniform `if` for each vertex, texture fetches included, so the page compiles the shader once
// per mode with the uniform declared as that constant (the text is otherwise the file's own).
function specialised(source, uniform, value) {
  const declaration = `uniform int ${uniform};`;
  if (!source.includes(declaration)) throw new Error(`the shader has no ${declaration}`);
  return source.replace(declaration, `const int ${uniform} = ${value};`);
}

async function sources(vertex, fragment) {
  return Promise.all([fetchText(`/shaders/${vertex}`), fetchText(`/shaders/${fragment}`)]);
}

// Compiling is asked for without waiting: the GPU process compiles while the page does other
// work (fetching the picture), and finishProgram waits only when the program is first drawn.
function startProgram(gl, [vs, fs], vertex, fragment) {
  const shader = (type, source) => {
    const sh = gl.createShader(type);
    gl.shaderSource(sh, source);
    gl.compileShader(sh);
    return sh;
  };
  const p = gl.createProgram(), shaders = [shader(gl.VERTEX_SHADER, vs), shader(gl.FRAGMENT_SHADER, fs)];
  shaders.forEach((sh) => gl.attachShader(p, sh));
  gl.linkProgram(p);
  return { p, shaders, names: [vertex, fragment] };
}

function finishProgram(gl, { p, shaders, names }) {
  shaders.forEach((sh, i) => {
    if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS))
      throw new Error(`shaders/${names[i]} does not compile: ${gl.getShaderInfoLog(sh)}`);
  });
  if (!gl.getProgramParameter(p, gl.LINK_STATUS))
    throw new Error(`${names[0]} + ${names[1]} do not link: ${gl.getProgramInfoLog(p)}`);
  const uniforms = {};
  const n = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
  for (let i = 0; i < n; ++i) {
    const info = gl.getActiveUniform(p, i);
    uniforms[info.name] = gl.getUniformLocation(p, info.name);
  }
  return { id: p, u: uniforms };
}

/** Decodes /api/cloud ("GSC1"): float positions (NaN for invalid points) and RGB bytes. */
export function decodeCloud(buffer) {
  const head = new DataView(buffer);
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (magic !== "GSC1") throw new Error("the cloud buffer is not GSC1");
  const n = head.getUint32(4, true), flags = head.getUint32(8, true);
  const origin = [0, 1, 2].map((k) => head.getFloat32(12 + 4 * k, true));
  const step = [0, 1, 2].map((k) => head.getFloat32(24 + 4 * k, true));
  const q = new Uint16Array(buffer, 36, 3 * n);
  const positions = new Float32Array(3 * n);
  for (let i = 0; i < 3 * n; i += 3) {
    if (q[i] === 65535 && q[i + 1] === 65535 && q[i + 2] === 65535) {
      positions[i] = positions[i + 1] = positions[i + 2] = NaN;
      continue;
    }
    positions[i] = origin[0] + q[i] * step[0];
    positions[i + 1] = origin[1] + q[i + 1] * step[1];
    positions[i + 2] = origin[2] + q[i + 2] * step[2];
  }
  const colors = flags & 1 ? new Uint8Array(buffer, 36 + 6 * n, 3 * n) : null;
  return { count: n, positions, colors };
}

/** Decodes /api/field ("GSF1"). */
export function decodeField(buffer) {
  const magic = String.fromCharCode(...new Uint8Array(buffer, 0, 4));
  if (magic !== "GSF1") throw new Error("the field buffer is not GSF1");
  const n = new DataView(buffer).getUint32(4, true);
  return new Float32Array(buffer.slice(8, 8 + 4 * n));
}

// The instanced grippers as one plain vertex list: every template vertex followed by its
// instance's 16 values. SwiftShader runs an instanced draw as one draw per instance (50 grippers
// cost about five times as much as their 7,200 vertices drawn at once); the shader is unchanged,
// its instance attributes simply advance per vertex instead of per instance.
function expandInstances(template, instances, count) {
  const vertices = template.length / 9, out = new Float32Array(count * vertices * 25);
  for (let i = 0, o = 0; i < count; ++i)
    for (let v = 0; v < vertices; ++v, o += 25) {
      out.set(template.subarray(9 * v, 9 * v + 9), o);
      out.set(instances.subarray(16 * i, 16 * i + 16), o + 9);
    }
  return out;
}

export class GlScene {
  static async create(canvas) {
    const gl = canvas.getContext("webgl2", { antialias: false, alpha: false, depth: true,
                                             preserveDrawingBuffer: false });
    if (!gl) throw new Error("this browser has no WebGL2 (needed to draw the scene)");
    const s = new GlScene();
    s.gl = gl;
    s.floatLinear = !!gl.getExtension("OES_texture_float_linear");
    const [points, grippers, mesh] = await Promise.all([
      sources("points.vert.glsl", "points.frag.glsl"), sources("grippers.vert.glsl", "shaded.frag.glsl"),
      sources("mesh.vert.glsl", "shaded.frag.glsl")]);
    // Colour modes 0 rgb, 1 scalar, 2 uniform, 3 categorical; grippers: scores or palette ids.
    // Software WebGL compiles one program at a time (about 0.15 s each) and the first picture
    // needs two or three of the seven: the likeliest start now, any other when first drawn,
    // and warmUp compiles the rest later.
    s.programs = new Map();
    s.started = new Map();
    s.sources = {
      points: (m) => [[specialised(points[0], "u_color_mode", m), points[1]], "points.vert.glsl", "points.frag.glsl"],
      grippers: (c) => [[specialised(grippers[0], "u_categorical", c), grippers[1]], "grippers.vert.glsl", "shaded.frag.glsl"],
      mesh: () => [mesh, "mesh.vert.glsl", "shaded.frag.glsl"],
    };
    s.start("points", 0);  // the cloud's own colours: the default colouring
    s.start("grippers", 0);
    s.vao = gl.createVertexArray();
    s.textures = new Map();
    s.full = null; s.progressive = null; s.pending = null;
    s.picture = null;
    return s;
  }

  /** The program `kind` (points, grippers, mesh) for `variant`, compiled on first use. */
  program(kind, variant = 0) {
    const key = this.start(kind, variant);
    if (!this.programs.has(key)) this.programs.set(key, finishProgram(this.gl, this.started.get(key)));
    return this.programs.get(key);
  }

  start(kind, variant) {
    const key = `${kind}:${variant}`;
    if (!this.started.has(key)) this.started.set(key, startProgram(this.gl, ...this.sources[kind](variant)));
    return key;
  }

  /** Compiles the programs not drawn yet, one per call (so that no call blocks for long);
   *  returns false once all are. */
  warmUp() {
    for (const [kind, variants] of [["points", [0, 1, 2, 3]], ["grippers", [0, 1]], ["mesh", [0]]])
      for (const v of variants)
        if (!this.programs.has(`${kind}:${v}`)) { this.program(kind, v); return true; }
    return false;
  }

  buffer(data) {
    const gl = this.gl, b = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    return b;
  }

  // A set of point buffers: the cloud's, or the same records in `order`.
  pointSet(cloud, scalars, visibility, order) {
    const gl = this.gl;
    const pick = (a, w) => (order ? permuted(a, w, order) : a);
    const set = { count: cloud.count, positions: this.buffer(pick(cloud.positions, 3)) };
    set.colors = cloud.colors ? this.buffer(pick(cloud.colors, 3)) : null;
    set.scalars = scalars ? this.buffer(pick(scalars, 1)) : null;
    set.visibility = visibility ? this.buffer(pick(visibility, 1)) : null;
    set.release = () => [set.positions, set.colors, set.scalars, set.visibility]
      .forEach((b) => b && gl.deleteBuffer(b));
    return set;
  }

  /** Uploads the cloud with the picture's field and visibility. The moving subsets (the same
   *  points in shuffled order) follow in prepareSubsets, so the first picture waits only
   *  for the points it draws. */
  setPoints(cloud, scalars, visibility) {
    if (this.full) this.full.release();
    if (this.progressive) this.progressive.release();
    this.full = this.pointSet(cloud, scalars, visibility, null);
    this.progressive = null;
    this.pending = cloud.count > kPageBudgetLimits.min ? { cloud, scalars, visibility } : null;
  }

  /** Builds the moving subsets of the last setPoints (at once if a moving frame needs them). */
  prepareSubsets() {
    const p = this.pending;
    if (!p) return;
    this.pending = null;
    if (!this.order || this.order.length !== p.cloud.count) this.order = progressiveOrder(p.cloud.count);
    this.progressive = this.pointSet(p.cloud, p.scalars, p.visibility, this.order);
  }

  colormapTexture(map) {
    if (this.textures.has(map.name)) return this.textures.get(map.name);
    const gl = this.gl, tex = gl.createTexture();
    const texels = new Float32Array(256 * 4);
    for (let i = 0; i < 256; ++i) {
      for (let c = 0; c < 3; ++c) texels[4 * i + c] = map.table[3 * i + c];
      texels[4 * i + 3] = 1;
    }
    gl.bindTexture(gl.TEXTURE_2D, tex);
    // RGBA32F as on the desktop; where float textures cannot be filtered, half floats can.
    if (this.floatLinear || map.categorical)
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, 256, 1, 0, gl.RGBA, gl.FLOAT, texels);
    else gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, 256, 1, 0, gl.RGBA, gl.FLOAT, texels);
    const filter = map.categorical ? gl.NEAREST : gl.LINEAR;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    this.textures.set(map.name, tex);
    return tex;
  }

  /** The picture's grippers (server JSON: template, instances, style). */
  setGrippers(g) {
    const gl = this.gl;
    if (this.gripperBuffers) this.gripperBuffers.forEach((b) => gl.deleteBuffer(b));
    this.gripperBuffers = null;
    this.gripperStyle = g;
    if (!g) return;
    const instances = new Float32Array(g.instances);
    this.gripperBuffers = [this.buffer(expandInstances(new Float32Array(g.template), instances, g.count))];
    if (g.inspected !== null) {
      const one = instances.subarray(16 * g.inspected, 16 * g.inspected + 16);
      this.gripperBuffers.push(this.buffer(expandInstances(new Float32Array(g.inspected_template), one, 1)));
    }
  }

  /** The picture's overlay (server JSON: sprites with values, one mesh), or null. */
  setOverlay(o) {
    const gl = this.gl;
    if (this.overlay) [this.overlay.positions, this.overlay.scalars, this.overlay.mesh]
      .forEach((b) => b && gl.deleteBuffer(b));
    this.overlay = null;
    if (!o) return;
    this.overlay = {
      style: o, count: o.values.length,
      positions: o.values.length ? this.buffer(new Float32Array(o.positions)) : null,
      scalars: o.values.length ? this.buffer(new Float32Array(o.values)) : null,
      mesh: o.mesh.length ? this.buffer(new Float32Array(o.mesh)) : null, meshVertices: o.mesh.length / 3,
    };
  }

  drawMesh(vp, eye, buffer, vertices, color) {
    const gl = this.gl, p = this.program("mesh");
    gl.useProgram(p.id);
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    for (let a = 1; a < 3; ++a) gl.disableVertexAttribArray(a);
    gl.uniformMatrix4fv(p.u.u_view_proj, false, vp);
    gl.uniform3f(p.u.u_color, ...color);
    gl.uniform3f(p.u.u_eye, ...eye);
    gl.drawArrays(gl.TRIANGLES, 0, vertices);
    gl.disableVertexAttribArray(0);
  }

  /** Draws `vertices` of expandInstances' records from `buffer`. */
  drawGrippers(vp, eye, background, buffer, vertices, dim, overSameDepth) {
    const gl = this.gl, g = this.gripperStyle, p = this.program("grippers", g.colormap.categorical ? 1 : 0);
    gl.useProgram(p.id);
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    for (let a = 0; a < 8; ++a) {
      gl.enableVertexAttribArray(a);
      gl.vertexAttribPointer(a, a === 7 ? 4 : 3, gl.FLOAT, false, 100, a * 12);
    }
    gl.uniformMatrix4fv(p.u.u_view_proj, false, vp);
    gl.uniform2f(p.u.u_range, g.range[0], g.range[1]);
    gl.uniform3f(p.u.u_flag_color, ...g.flagged_color);
    gl.uniform3f(p.u.u_eye, ...eye);
    gl.uniform1f(p.u.u_dim, dim);
    gl.uniform3f(p.u.u_dim_color, ...background);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.colormapTexture(g.colormap));
    gl.uniform1i(p.u.u_colormap, 0);
    gl.enable(gl.CULL_FACE);
    gl.cullFace(gl.BACK);
    gl.frontFace(gl.CCW);
    if (overSameDepth) gl.depthFunc(gl.LEQUAL);
    gl.drawArrays(gl.TRIANGLES, 0, vertices);
    gl.disable(gl.CULL_FACE);
    gl.depthFunc(gl.LESS);
    for (let a = 0; a < 8; ++a) gl.disableVertexAttribArray(a);
  }

  drawPoints(set, style, vp) {
    const gl = this.gl, p = this.program("points", style.mode);
    gl.useProgram(p.id);
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, set.positions);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    const colors = style.mode === 0 || style.zero_context ? set.colors : null;
    if (colors) {
      gl.bindBuffer(gl.ARRAY_BUFFER, colors);
      gl.enableVertexAttribArray(1);
      gl.vertexAttribPointer(1, 3, gl.UNSIGNED_BYTE, true, 0, 0);
    } else { gl.disableVertexAttribArray(1); gl.vertexAttrib3f(1, 0.8, 0.8, 0.8); }
    const scalars = style.mode === 1 || style.mode === 3 ? set.scalars : null;
    if (scalars) {
      gl.bindBuffer(gl.ARRAY_BUFFER, scalars);
      gl.enableVertexAttribArray(2);
      gl.vertexAttribPointer(2, 1, gl.FLOAT, false, 0, 0);
    } else { gl.disableVertexAttribArray(2); gl.vertexAttrib1f(2, 0); }
    if (set.visibility) {
      gl.bindBuffer(gl.ARRAY_BUFFER, set.visibility);
      gl.enableVertexAttribArray(3);
      gl.vertexAttribPointer(3, 1, gl.UNSIGNED_BYTE, false, 0, 0);
    } else { gl.disableVertexAttribArray(3); gl.vertexAttrib1f(3, 1); }
    gl.uniformMatrix4fv(p.u.u_view_proj, false, vp);
    gl.uniform1f(p.u.u_point_size, style.point_size);
    gl.uniform2f(p.u.u_range, style.range[0], style.range[1]);
    gl.uniform3f(p.u.u_uniform_color, ...style.uniform_color);
    gl.uniform3f(p.u.u_nan_color, ...style.nan_color);
    gl.uniform1i(p.u.u_round, style.round ? 1 : 0);
    gl.uniform1f(p.u.u_muted, style.muted);
    gl.uniform1i(p.u.u_zero_context, style.zero_context && colors ? 1 : 0);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.colormapTexture(style.colormap));
    gl.uniform1i(p.u.u_colormap, 0);
    gl.drawArrays(gl.POINTS, 0, set.count);
    for (let a = 0; a < 4; ++a) gl.disableVertexAttribArray(a);
  }

  /** Draws `picture` (its style, grippers) from `view`: every point, or while the camera
   *  moves `budget` of them (an even subset; null or at least the cloud: every point). Returns
   *  how many points it drew. */
  draw(picture, view, budget = null) {
    const gl = this.gl;
    gl.viewport(0, 0, view.width, view.height);
    gl.disable(gl.BLEND);
    gl.disable(gl.CULL_FACE);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.depthMask(true);
    const bg = picture.background;
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clearDepth(1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const vp = viewProjection(view);
    const o = this.overlay;
    if (o && o.count) {
      const st = o.style;
      this.drawPoints({ count: o.count, positions: o.positions, colors: null, scalars: o.scalars, visibility: null },
                      { mode: st.colormap.categorical ? 3 : 1, colormap: st.colormap, range: st.range,
                        point_size: st.point_size, round: true, uniform_color: [0.8, 0.8, 0.8],
                        nan_color: [0.5, 0.5, 0.5], muted: 0, zero_context: false }, vp);
    }
    if (o && o.meshVertices) this.drawMesh(vp, view.eye, o.mesh, o.meshVertices, o.style.mesh_color);
    const g = this.gripperStyle;
    if (g && this.gripperBuffers) {
      const [all, bold] = this.gripperBuffers;
      this.drawGrippers(vp, view.eye, bg, all, g.count * g.template.length / 9, g.dim, false);
      if (bold) this.drawGrippers(vp, view.eye, bg, bold, g.inspected_template.length / 9, g.dim, true);
    }
    const full = this.full;
    if (!full) return 0;
    if (budget !== null && budget < full.count) this.prepareSubsets();
    if (budget !== null && budget < full.count && this.progressive) {
      const style = picture.point_style;
      this.drawPoints({ ...this.progressive, count: budget },
                      { ...style, point_size: movingPointSize(style.point_size, full.count / budget) }, vp);
      return budget;
    }
    this.drawPoints(full, picture.point_style, vp);
    return full.count;
  }
}
