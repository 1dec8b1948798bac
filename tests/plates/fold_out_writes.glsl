#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 942,
  "TITLE": "Locals a call or a swizzle writes",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "locals written only through a user function's out parameter and a swizzle, read in conditions after"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 942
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

uniform float p_x;    // {"LABEL": "x", "DEFAULT": 0.75, "MIN": 0.5, "MAX": 0.9}

const bool OUTS_GLOW = true;  // {"FEATURE": "glow", "LABEL": "a green glow by the fraction"}

void outs_set(out float x) { x = 4.0; }

// Locals written only through a user function's out parameter or a swizzle: neither
// keeps its initialiser. (modf's out argument: tests/test_specialise.py, while the WGSL
// port declares modf's target a let.)
vec3 plate(vec2 uv) {
    vec3 col = vec3(0.1);
    float part = fract(p_x + 3.0);
    if (OUTS_GLOW && part > 0.5) col.g += 0.3 * part;
    float four = 1.0;
    outs_set(four);
    if (four < 2.0) col.r += 0.3;
    vec2 v = vec2(1.0);
    v.y = 3.0;
    if (v.y < 2.0) col.b += 0.4;
    return col + vec3(0.0, uv.y * 0.2, part * 0.3);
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
