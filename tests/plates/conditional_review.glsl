#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 995,
  "TITLE": "What review found in the lowering of sides into ifs",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "Four cases a review of the ?: and && / || lowering found wrong in Blink, before it was merged: an inout argument whose file-scope variable the callee also writes, inside ?: (the global copied and its write-back undoing the inout's); a side inside a side, beside a temporary of the statement (which the inner one lost: a port that did not compile); the write-back of a swizzle passed to inout in the left of && or the condition of ?:, which must run before the right side does (it ran after); and a matrix compound assignment into an element indexed by a matrix expression (an internal error). Each renders exact on every target now"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 995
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

vec3 plate(vec2 uv) {
    acc = uv.x;
    float r1 = uv.y > p_a ? f1(acc) : 0.25;
    float r2 = float(floatBitsToUint(uv * 2.0).x >> 20u) + (uv.x > 0.5 ? (uv.y > 0.5 ? float(floatBitsToUint(uv * 3.0).y >> 20u) : 1.0) : 2.0);
    vec2 v = uv;
    bool r3 = f2(v.xy, 0.25) > 0.0 && f2(v.yx, 0.5) > 0.0;
    vec2 w = uv;
    float r4 = f2(w.xy, 0.25) > 0.0 ? f2(w.yx, 0.5) : 0.0;
    mat2 ms[2] = mat2[2](mat2(uv.x), mat2(uv.y));
    mat2 n = mat2(uv.x, 0.2, 0.3, uv.y);
    ms[int((n * uv).x > 0.3)] *= 2.0;
    vec3 col = vec3(fract(acc * 0.1), r1 * 0.1, fract(r2 * 0.01));
    col += vec3(fract(v * 0.3), fract(w.x * 0.2) + float(r3) * 0.1 + r4 * 0.1) * 0.5;
    col += vec3(ms[0][0].x, ms[1][1].y, 0.0) * 0.1;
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
