#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 940,
  "TITLE": "Calls the folder must keep",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a global call counter incremented by a function left of && and || whose right side is a feature switched off, and in a ternary's condition"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 940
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

uniform float p_mix;  // {"LABEL": "how much the call count shows", "DEFAULT": 0.8, "MIN": 0.4, "MAX": 1.0}

const bool SFX_BAND = true;  // {"FEATURE": "band", "LABEL": "a red band behind the first test"}
const bool SFX_RING = true;  // {"FEATURE": "ring", "LABEL": "a green ring behind the second test"}

// Each pixel counts its calls: a fold that drops a call changes the colour.
int sfx_calls = 0;
bool sfx_bump(float x) { sfx_calls += 1; return x > 0.5; }

vec3 plate(vec2 uv) {
    vec3 col = vec3(0.1);
    if (sfx_bump(uv.x) && SFX_BAND) col.r += 0.3;          // off: false, and bump still runs
    if (sfx_bump(uv.y) || !SFX_RING) col.g += 0.2;         // off: true, and bump still runs
    float s = (sfx_bump(1.0 - uv.x) && SFX_BAND) ? 0.2 : 0.0;
    if (SFX_RING && sfx_bump(uv.y)) col.g += 0.1;          // off: bump is never called
    col.b += float(sfx_calls) * 0.15 * p_mix + s;
    return col;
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
