#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 964,
  "TITLE": "min, max and clamp with a NaN operand",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a slab test whose x bounds are 0/0 on the left half: min and max return the operand that is not NaN, as IEEE minNum/maxNum; clamp of NaN is its low bound"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 964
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

uniform float p_gain;  // {"LABEL": "box height", "DEFAULT": 0.6, "MIN": 0.2, "MAX": 1.0}

// A ray through a flat box, slab by slab. On the left half the ray lies in the box's
// plane with an exact zero in its direction, so both x bounds are (0 - 0) / 0, NaN
// (every zero computed, so no compiler folds it). GL's min and max return the operand
// that is not NaN (IEEE minNum / maxNum): the y slab alone decides there and the box is
// seen; a min or max that returned the NaN would black the left half out.
vec3 plate(vec2 uv) {
    float side = floor(uv.x * 2.0);                  // 0 on the left, 1 on the right
    float flat_x = floor(uv.y * 0.5);                // 0: the box's x extent is [0, 0]
    vec2 dir = vec2(side * 0.5, 1.0);
    vec2 org = vec2(side * 0.25, uv.y - 1.0);
    vec2 lo = vec2(flat_x, 0.0), hi = vec2(flat_x, p_gain);
    vec2 t0 = (lo - org) / dir, t1 = (hi - org) / dir;
    vec2 tn = min(t0, t1), tf = max(t0, t1);
    float enter = max(tn.x, tn.y), leave = min(tf.x, tf.y);
    float nan = t0.x * (1.0 - side);                 // NaN on the left, 0 on the right
    float c = clamp(nan, 0.25, 0.75);                // NaN clamped: min(max(NaN, lo), hi) is lo
    float m = min(nan, uv.y) + max(uv.x, nan);
    return vec3(enter < leave ? clamp(enter, 0.0, 1.0) : 0.1, c, m * 0.5);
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
