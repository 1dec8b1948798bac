#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 920,
  "TITLE": "Switches and do-whiles",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a switch on an int param and on a computed value: case lists, default first or between cases, a case with a builtin lowered through a temporary and no braces, a switch in a loop that continues and breaks; do-whiles with and without a continue"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 920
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

uniform int p_mode;  // {"LABEL": "mode", "DEFAULT": 1, "MIN": 0, "MAX": 4}

float shade(vec2 uv, int m) {
    float r = 0.1;
    switch (m) {
    default:
        r = 0.9;
        break;
    case 0:
    case 3:
        r = any(greaterThan(uv, vec2(0.5, 0.3))) ? 0.7 : 0.2;
        break;
    case 1:
        bvec2 on = lessThan(uv, vec2(0.6));
        r = all(on) ? 0.4 : 0.6;
        break;
    case 2:
        r = uv.x * uv.y;
    }
    return r;
}

vec3 plate(vec2 uv) {
    float g = shade(uv, p_mode);
    float b = 0.0;
    for (int i = 0; i < 6; i++) {
        switch (i + int(uv.x * 3.0)) {
        case 1: continue;
        case 2: b += 0.1; break;
        case 6: break;
        default: b += 0.05;
        }
        if (b > 0.3) break;
    }
    int n = 0;
    float x = uv.y;
    do { x = x * 1.5 + 0.1; n++; } while (x < 1.0 && n < 8);
    int k = 0;
    float odd = 0.0;
    do {
        k++;
        if (k % 2 == 0) continue;
        odd += 0.1;
        if (odd > uv.x) break;
    } while (k < 7);
    return vec3(g, b + float(n) * 0.05, odd);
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
