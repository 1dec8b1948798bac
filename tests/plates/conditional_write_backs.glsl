#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 996,
  "TITLE": "Write-backs in the condition of ?: and the left of && that the rest reads",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "An out or inout argument that is a swizzle, a file-scope variable the callee also reads, or a bvec component goes through a copy written back after the statement; in the condition of ?: or the left of && / ||, what follows reads it after the call returns, as GLSL writes it back then. The Blink port read it before the write-back (found by a second review: three silent miscompiles, there before the ?: and && / || lowering, and a fourth, a ?: inside an && side, that lowering had brought); the ?: or && / || now becomes ifs, the write-backs between the condition and the side. And a side that needs a temporary after an effect in the outer condition, which had been refused"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 996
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
uniform float p_a;  // {"LABEL": "a", "DEFAULT": 0.5, "MIN": 0.0, "MAX": 1.0}

float acc = 0.0;

float f1(inout float x) {
    acc += 10.0;
    x += 1.0;
    return x;
}

float f2(inout vec2 o, float k) {
    o = o * 2.0 + k;
    return 1.0;
}

bool flip(inout bool b) {
    b = !b;
    return true;
}

vec3 plate(vec2 uv) {
    vec2 v = uv;
    float r1 = f2(v.xy, 0.25) > 0.0 ? v.x : 0.0;
    vec2 w = uv;
    bool r2 = f2(w.yx, p_a) > 0.0 && w.y > 0.6;
    acc = uv.x;
    float r3 = f1(acc) > 0.0 ? acc : 0.25;
    bvec2 bb = bvec2(uv.x > 0.5, false);
    float r4 = flip(bb.x) ? float(bb.x) : 0.5;
    vec2 z = uv;
    float r5 = 0.0;
    if (uv.y > 0.1 && (f2(z.xy, 0.25) > 0.0 ? z.x > 0.6 : false)) r5 = 1.0;
    float r6 = f1(acc) > 11.0 ? (uv.y > 0.5 ? float(floatBitsToUint(uv * 3.0).y >> 20u) : 1.0) : 2.0;
    vec3 col = vec3(fract(r1), float(r2) * 0.5 + r5 * 0.25, fract(r3 * 0.1));
    col += vec3(r4 * 0.3, fract(z.x) * 0.2, fract(r6 * 0.01) * 0.2);
    return fract(col + vec3(fract(v.y), fract(w.x), fract(acc * 0.01)) * 0.1);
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
