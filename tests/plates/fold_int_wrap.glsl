#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 941,
  "TITLE": "Int and uint arithmetic as the GPU wraps it",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "int and uint products, sums and shifts past 32 bits, wrapping in two's complement, and an int division truncating toward zero, each tested in a condition the folder sees as constant"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 941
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

uniform int p_k;      // {"LABEL": "multiplier", "DEFAULT": 1, "MIN": 1, "MAX": 3}
uniform float p_lift; // {"LABEL": "lift", "DEFAULT": 0.1, "MIN": 0.0, "MAX": 0.2}

const bool WRAP_TINT = true;  // {"FEATURE": "tint", "LABEL": "a blue tint by the uint tests"}

// GLSL ES 3.00 ints and uints wrap in 32-bit two's complement. Each overflow is of a
// local by a constant (no target folds a constant expression that overflows).
vec3 plate(vec2 uv) {
    vec3 col = vec3(p_lift);
    int big = 65536 * p_k;
    if (big * 65536 == 0) col.r += 0.3;                    // k * 2^32 wraps to 0
    int most = 2147483647 - p_k + 1;
    if (most + p_k < 0) col.r += 0.2;                      // INT_MAX + 1 wraps below 0
    int high = (p_k & 1) << 30;
    if ((high << 1) < 0) col.g += 0.3;                     // into the sign bit, for odd k
    int down = -7 * p_k;
    if (down / 2 == -3 * p_k) col.g += 0.2;                // toward zero, not floor
    uint u = 4294967295u - uint(p_k) + 1u;
    if (WRAP_TINT && u + 2u == uint(2 - p_k)) col.b += 0.3;
    if (WRAP_TINT && (u >> 31) == 1u) col.b += 0.2;
    return col + vec3(0.0, 0.0, uv.x * 0.2);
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
