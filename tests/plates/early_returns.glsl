#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 901,
  "TITLE": "Early returns",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "returns inside nested loops, a switch, a chain of ifs, a void function"
  ],
  "PALETTE": "FRACTALS",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 901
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

uniform float p_scale; // {"LABEL": "scale of the grid", "DEFAULT": 1.0, "MIN": 0.5, "MAX": 2.0}

// A return inside two nested loops.
float first_hit(vec2 p) {
    for (int i = 0; i < 8; i++) {
        for (int j = 0; j < 8; j++) {
            vec2 c = (vec2(float(i), float(j)) + 0.5) / 8.0;
            if (length(p - c) < 0.05) return float(i * 8 + j + 1) / 64.0;
        }
    }
    return -1.0;
}

// Returns in a chain of ifs and inside a switch.
float classify(float v) {
    if (v < 0.0) return 0.1;
    int k = int(v * 4.0);
    switch (k) {
    case 0:
        return 0.3;
    case 1:
        if (v > 0.4) return 0.45;
        break;
    default:
        break;
    }
    if (v > 0.9) {
        return 0.95;
    }
    return v;
}

// A loop that calls a function with early returns, and returns from inside itself.
float march(vec2 p) {
    float acc = 0.0;
    for (int s = 0; s < 6; s++) {
        float h = first_hit(p + vec2(float(s) * 0.011, 0.0));
        if (h > 0.0) {
            acc += classify(h);
            if (acc > 1.5) return acc * 0.5;
        }
    }
    return acc;
}

// A void function that leaves early.
void tint(inout vec3 c, float v) {
    if (v <= 0.0) return;
    c.g += 0.25 * v;
}

vec3 plate(vec2 uv) {
    float m = march(uv * p_scale);
    vec3 c = vec3(m * 0.5, classify(uv.x), 0.2);
    tint(c, uv.y - 0.5);
    return c;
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
