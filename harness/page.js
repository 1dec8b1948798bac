// The page's render path (harness/page.py): the plate's fragment shader on one
// full-screen triangle in WebGL2, drawn into an RGBA32F framebuffer, read back as floats.
"use strict";

const formaCanvas = document.createElement("canvas");
const formaGL = formaCanvas.getContext("webgl2", {antialias: false, preserveDrawingBuffer: false});

function formaInfo() {
  const gl = formaGL;
  if (!gl) return {error: "WebGL2"};
  if (!gl.getExtension("EXT_color_buffer_float")) return {error: "EXT_color_buffer_float"};
  const dbg = gl.getExtension("WEBGL_debug_renderer_info");
  return {renderer: dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER)};
}

function formaCompile(gl, type, text) {
  const s = gl.createShader(type);
  gl.shaderSource(s, text);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
    const log = gl.getShaderInfoLog(s);
    gl.deleteShader(s);
    throw new Error(log || "compile failed");
  }
  return s;
}

const formaPrograms = new Map();

function formaProgram(gl, vertex, fragment) {
  const key = vertex + "\u0000" + fragment;
  if (formaPrograms.has(key)) return formaPrograms.get(key);
  const p = gl.createProgram();
  gl.attachShader(p, formaCompile(gl, gl.VERTEX_SHADER, vertex));
  gl.attachShader(p, formaCompile(gl, gl.FRAGMENT_SHADER, fragment));
  gl.bindAttribLocation(p, 0, "a_pos");
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(p) || "link failed");
  formaPrograms.set(key, p);
  return p;
}

// Each active uniform by the type the program declares, as the page sets it.
function formaUniforms(gl, p, values) {
  const n = gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS);
  for (let i = 0; i < n; i++) {
    const u = gl.getActiveUniform(p, i);
    const name = u.name.endsWith("[0]") ? u.name.slice(0, -3) : u.name;
    if (!(name in values)) continue;
    const v = [].concat(values[name]);
    const at = gl.getUniformLocation(p, u.name);
    switch (u.type) {
      case gl.FLOAT: gl.uniform1fv(at, v); break;
      case gl.FLOAT_VEC2: gl.uniform2fv(at, v); break;
      case gl.FLOAT_VEC3: gl.uniform3fv(at, v); break;
      case gl.FLOAT_VEC4: gl.uniform4fv(at, v); break;
      case gl.INT: case gl.BOOL: gl.uniform1iv(at, v.map(Math.trunc)); break;
      case gl.INT_VEC2: case gl.BOOL_VEC2: gl.uniform2iv(at, v.map(Math.trunc)); break;
      case gl.INT_VEC3: case gl.BOOL_VEC3: gl.uniform3iv(at, v.map(Math.trunc)); break;
      case gl.INT_VEC4: case gl.BOOL_VEC4: gl.uniform4iv(at, v.map(Math.trunc)); break;
      case gl.UNSIGNED_INT: gl.uniform1uiv(at, v.map(Math.trunc)); break;
      case gl.SAMPLER_2D: gl.uniform1i(at, v[0]); break;  // the texture unit
      default: throw new Error("uniform " + name + " has a type the page does not set");
    }
  }
}

function formaFloats(b64) {
  const s = atob(b64);
  const bytes = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}

// Each image input as the page binds it: RGBA16F (filterable in WebGL2, where RGBA32F
// is not), bottom row first, linear, clamped to the edge or repeating, no mipmaps.
function formaTextures(gl, textures) {
  const made = [];
  textures.forEach((t, unit) => {
    const tex = gl.createTexture();
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA16F, t.w, t.h, 0, gl.RGBA, gl.FLOAT, formaFloats(t.data));
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    const wrap = t.wrap === "repeat" ? gl.REPEAT : gl.CLAMP_TO_EDGE;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrap);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrap);
    made.push(tex);
  });
  gl.activeTexture(gl.TEXTURE0);
  return made;
}

function formaBase64(bytes) {
  let s = "";
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

// `repeat` frames, each timed with a one-pixel readback as its sync, then every pixel.
function formaRender(vertex, fragment, triangle, w, h, values, repeat, textures) {
  const gl = formaGL;
  let p;
  try { p = formaProgram(gl, vertex, fragment); } catch (e) { return {error: String(e.message)}; }
  const inputs = formaTextures(gl, textures || []);
  (textures || []).forEach((t, unit) => { values[t.name] = unit; });
  const tex = gl.createTexture();
  gl.activeTexture(gl.TEXTURE0 + inputs.length);  // the target's unit is none of theirs
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, w, h);
  const fbo = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) return {error: "RGBA32F framebuffer incomplete"};
  const vbo = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(triangle), gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  gl.viewport(0, 0, w, h);
  gl.useProgram(p);
  try { formaUniforms(gl, p, values); } catch (e) { return {error: String(e.message)}; }
  const one = new Float32Array(4);
  const times = [];
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    gl.clearColor(0, 0, 0, 0);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, one);
    times.push(performance.now() - t0);
  }
  const pixels = new Float32Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, pixels);
  const err = gl.getError();
  gl.deleteFramebuffer(fbo); gl.deleteTexture(tex); gl.deleteBuffer(vbo);
  inputs.forEach((t) => gl.deleteTexture(t));
  gl.activeTexture(gl.TEXTURE0);
  if (err !== gl.NO_ERROR) return {error: "WebGL error 0x" + err.toString(16)};
  return {pixels: formaBase64(new Uint8Array(pixels.buffer)), times: times};
}
