#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 902,
  "TITLE": "uint32 hash",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "h = hash(x ^ hash(y + 0x9E3779B9)), exact uint32, read back in [0, 1)"
  ],
  "PALETTE": "FRACTALS",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 902
  }
}*/

// @kit head — shaders/kit/head.glsl, shared by every plate; `forma kit` restamps it
uniform vec2 u_res;     // the canvas backing resolution, in pixels
uniform float u_t;      // seconds; 0 is the still frame
uniform float u_phase;  // this plate's own grid phase, 0..1
// the plate's order accent as cosine-gradient coefficients
uniform vec3 u_pal_a;
uniform vec3 u_pal_b;
uniform vec3 u_pal_c;
uniform vec3 u_pal_d;

/* The order's ramp — the same cosine formulation the JS kit uses, so a
   plate keeps its classification colour in either language. */
vec3 ramp(float t){
    return clamp(u_pal_a + u_pal_b * cos(6.28318530718 * (u_pal_c * t + u_pal_d)), 0.0, 1.0);
}

/* Sawtooth and triangle on this plate's phase, mirroring the JS kit. */
float cycle(float t, float period){ return fract(t / period + u_phase); }
float pingpong(float t, float period){
    float u = cycle(t, period);
    return u < 0.5 ? u * 2.0 : 2.0 - u * 2.0;
}
// @kit end

uniform float p_cells; // {"LABEL": "cells across", "DEFAULT": 23.5, "MIN": 4.0, "MAX": 64.0}

// A 32-bit integer hash: shifts, xor, and multiplication by constants of 2^31 and above.
uint hash_u(uint x) {
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

// The page's hash2: exact uint32, read back as a float in [0, 1).
float hash2(vec2 p) {
    uvec2 q = uvec2(ivec2(floor(p)) + ivec2(4096));
    uint h = hash_u(q.x ^ hash_u(q.y + 0x9E3779B9u));
    return float(h) * (1.0 / 4294967296.0);
}

// Division, modulo, order and a logical shift of values at and past 2^31.
float extras(uint h) {
    uint a = h / 7u;
    uint b = h % 1000u;
    uint s = h >> 31u;
    float big = h > 0x80000000u ? 0.5 : 0.0;
    float order = a <= b ? 0.25 : 0.0;
    return big + order + float(b) / 4000.0 + float(s) * 0.125;
}

// The default is 23.5 cells, not 24: at 24 a cell edge falls exactly on a pixel centre
// (column 26 of 318), where TouchDesigner's interpolated vUV and the page's exact
// gl_FragCoord land on either side of it and hash different cells.
vec3 plate(vec2 uv) {
    vec2 cell = uv * p_cells;
    uint raw = hash_u(uint(cell.x) * 1973u + uint(cell.y) * 9277u);
    return vec3(hash2(cell), extras(raw), float(raw >> 8u) / 16777216.0);
}

// @kit main — shaders/kit/main.glsl, shared by every plate; `forma kit` restamps it
out vec4 fragColor;
void main(){
    // FORMA's uv runs y-down, matching its canvas; gl_FragCoord runs up and
    // already stands at the pixel centre
    vec2 uv = vec2(gl_FragCoord.x / u_res.x, 1.0 - gl_FragCoord.y / u_res.y);
    fragColor = vec4(plate(uv), 1.0);
}
// @kit end
