#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 994,
  "TITLE": "A component of a file-scope vector passed to out inside && in a do-while's test",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "do { k++; } while (k < 2 && h3(g1.y)) with h3(out int a) and g1 a file-scope ivec2: the test moves to the end of the body, the && becomes ifs, and g1.y is written back from a copy after the call. The long run's program 5266 (seed 0), a silent Blink miscompile of the same kind as program 258's (fixed with it)"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 994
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

struct S1 {
    float a;
    ivec2 b;
    vec2 c;
};
const bool F_glow = true; // {"FEATURE": "glow", "LABEL": "switch glow"}
const int K3[3] = int[3](72, 61, 90);
ivec2 g1 = ivec2(21, 26);
vec2 g2 = vec2(-2.0, 0.875);

bool h3(out int a4) {
    a4 = 5;
    S1 l6 = S1(1.0, ivec2(g1.x), vec2(1.0));
    return any(isinf(clamp(vec3(-0.5, 1.375, -1.625), 0.0, 2.0)));
}

vec3 plate(vec2 uv) {
    vec3 col = vec3(0.0);
    int k17 = 0;
    do {
        k17++;
    } while (k17 < 2 && h3(g1.y));
    col.y += float(g1.y & 255) / 128.0;
    return 0.5 + 0.5 * sin(col);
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
