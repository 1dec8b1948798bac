#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 967,
  "TITLE": "Calls that advance a global, in GLSL's order",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "vec2(next(), next()), via() - next() and a call's arguments, where next() advances a file-scope variable (directly or through another call): left to right, as GLSL evaluates them"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 967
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

uniform float p_gain;  // {"LABEL": "step of each call", "DEFAULT": 0.25, "MIN": 0.05, "MAX": 0.5}

// next() advances a global, not a parameter: GLSL evaluates a call's arguments left to
// right (GLSL ES 3.00 6.1.1), where C++ leaves the order open (g++ goes right to left),
// so each call is taken first. A binary operator's operands have no order in GLSL ES
// (5.9), so the front end refuses `via() - next()`; those calls stand one a statement.
float cnt = 0.0;
float next() { cnt += p_gain; return cnt; }
float via() { return next() * 2.0; }          // a global written through another call
float pair(float a, float b) { return a * 0.5 + b; }

vec3 plate(vec2 uv) {
    cnt = uv.x;
    vec2 v = vec2(next(), next());
    float d = via();
    d -= next();
    float p = pair(next(), uv.y);
    float q = pair(uv.y, next());
    q += cnt;
    return vec3(v.y - v.x + d * 0.3, fract(p), fract(q * 0.5));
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
