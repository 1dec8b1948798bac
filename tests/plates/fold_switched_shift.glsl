#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 991,
  "TITLE": "Integer constants past 32 bits through several feature switches",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "(F_glow ? 2891336453u : 3u) << ((F_tint ? p_n : p_n) & 31) with p_n baked: every operand a constant, so naga evaluates the shift when compiling and refuses one that loses a set bit, where GLSL keeps the low 32 bits; the WGSL port writes the value at each setting of the switches, nested (the generator's seed 0, program 102, an invalid baked port: one switch was folded so, two were not); and an integer vector through three switches"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 991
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
uniform int p_n;           // {"LABEL": "n", "DEFAULT": 3, "MIN": 0, "MAX": 6}
const bool F_glow = true;  // {"FEATURE": "glow", "LABEL": "switch glow"}
const bool F_tint = true;  // {"FEATURE": "tint", "LABEL": "switch tint"}
const bool F_warm = false; // {"FEATURE": "warm", "LABEL": "switch warm"}

vec3 plate(vec2 uv) {
    vec3 col = vec3(0.25 + 0.5 * uv.x);
    // a uint past 32 bits through two switches, once p_n is baked
    col.x += float((((F_glow ? 2891336453u : 3u) << ((F_tint ? p_n : p_n) & 31))) >> 24u) / 255.0;
    // an integer vector through three
    uvec2 h = (F_warm ? uvec2(0x9E3779B9u, 7u) : uvec2(747796405u, 1u)) << uvec2(uint((F_glow ? p_n : 1) + (F_tint ? 2 : 0)));
    col.yz += vec2(h >> 28u) / 15.0;
    return fract(col);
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
