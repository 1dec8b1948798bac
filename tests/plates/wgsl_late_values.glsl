#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 956,
  "TITLE": "Values set late, steps a continue reaches",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "file-scope constants of builtins no compiler evaluates ahead (mix, smoothstep, reflect, mod) and one reading another, modf into a global, a for step of several statements and a do-while test that assigns, each reached by a continue, a do body shadowing the name its test reads"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 956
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

// WGSL's constant evaluator has no mix or smoothstep
const vec3 TINT = mix(vec3(0.2, 0.4, 0.9), vec3(1.0, 0.6, 0.1), 0.35);
const float EDGE = smoothstep(0.0, 1.0, 0.3) * TINT.y;
const vec2 BEND = reflect(vec2(0.6, 0.8), vec2(0.0, 1.0)) * mod(7.0, 4.0);
float whole = 0.0;

vec3 plate(vec2 uv) {
    float f = modf(uv.x * 6.0 + p_gain, whole);
    vec2 p = (uv - 0.5) * BEND;
    // the step runs on every continue, as the test of the do-while does
    float x = 0.0;
    for (int i = 0; i < 6; x += float(i++) * 0.04) {
        if (x > p.x + 0.3) continue;
        x += 0.01;
    }
    float y = uv.y;
    do { y += 0.2; if (y > 1.0) continue; y += 0.05; } while ((y += 0.1) < 1.5);
    float n = 0.0;
    do { float n = 4.0; y -= n * 0.01; } while (++n < 3.0 && n < 2.0);
    return TINT * (f * 0.5 + EDGE) + vec3(x, y * 0.2 + whole * 0.05, n * 0.1);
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
