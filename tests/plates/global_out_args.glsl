#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 955,
  "TITLE": "Globals as out arguments",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a file-scope variable and a component of one passed to out and inout parameters, one to a function that also reads it: copied in and back, as GLSL passes them"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 955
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

uniform float p_gain;  // {"LABEL": "gain", "DEFAULT": 0.4, "MIN": 0.0, "MAX": 1.0}

float glow = 0.2;
vec2 drift = vec2(0.1, 0.3);
vec3 spots = vec3(0.1, 0.2, 0.3);
void halve(inout float x) { x *= 0.5; }
void turn(inout vec2 p, float a) { p = vec2(p.x * cos(a) - p.y * sin(a), p.x * sin(a) + p.y * cos(a)); }
void put(out float x, float v) { x = v; }
// reads the global it is handed: the copy in GLSL's calling convention leaves it as it was
float addGlow(inout float x) { x += 0.3; return glow; }

vec3 plate(vec2 uv) {
    glow = uv.x;
    halve(glow);
    drift = uv;
    turn(drift, 0.5 + p_gain);
    put(spots.y, uv.y);
    halve(drift.y);
    float seen = addGlow(glow);
    return vec3(glow * 0.6 + seen * 0.4, drift.x * 0.5 + drift.y, spots.y + spots.z);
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
