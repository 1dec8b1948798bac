#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 943,
  "TITLE": "Loop bounds from below zero",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "the loop idiom if (float(i) >= K) break; starting below zero, with >, and with the counter written in the body, K baked"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 943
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

uniform float p_stop; // {"LABEL": "where the loops stop", "DEFAULT": -1.5, "MIN": -3.0, "MAX": 6.0}
uniform float p_far;  // {"LABEL": "where the striding loop stops", "DEFAULT": 5.0, "MIN": 1.0, "MAX": 7.0}

const bool LOOP_SHADE = true;  // {"FEATURE": "shade", "LABEL": "a shade across x"}

// The plate's loop idiom from below zero, with >, and with i written in the body: the
// bound a baked stop gives is exact for each.
vec3 plate(vec2 uv) {
    float acc = 0.0;
    for (int i = -2; i < 8; i++) {
        if (float(i) >= p_stop) break;
        acc += 0.1;
    }
    float gt = 0.0;
    for (int j = -4; j < 4; j++) {
        if (float(j) > p_stop) break;
        gt += 0.05;
    }
    float stride = 0.0;
    for (int k = 0; k < 8; k++) {
        if (float(k) >= p_far) break;
        k += 1;
        stride += 0.08;
    }
    vec3 col = vec3(acc, gt, stride) + vec3(0.1);
    if (LOOP_SHADE) col *= 0.6 + 0.4 * uv.x;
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
