#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 921,
  "TITLE": "Inverse hyperbolic functions",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "asinh, acosh and atanh of scalars and vectors across their domains: near 0, near 1, large, negative"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 921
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

uniform float p_gain;  // {"LABEL": "gain", "DEFAULT": 1.0, "MIN": 0.1, "MAX": 4.0}

vec3 plate(vec2 uv) {
    float x = (uv.x - 0.5) * 8.0 * p_gain;           // -4 .. 4, through 0
    float small = asinh(x * 1.0e-4) * 1.0e4 * 0.05;  // asinh near 0 is x
    vec2 a = asinh(vec2(x, x * 1000.0)) * vec2(0.2, 0.05);
    float c = acosh(1.0 + uv.y * uv.y * 3.0) * 0.4;  // from 1 up
    vec2 t = atanh(vec2(uv.y * 1.8 - 0.9, (uv.x - 0.5) * 1.0e-3)) * vec2(0.3, 400.0);
    return vec3(0.5 + a.x + small, c + t.x * 0.2, 0.5 + a.y * 0.2 + t.y * 0.2);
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
