#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 993,
  "TITLE": "A file-scope variable passed to inout inside && in a loop's test",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "while (k < 3 && (h2(g1) > 2)) with h2(inout float a) reading the file-scope g1 too: the && becomes ifs, the inout argument goes through a copy written back after the call, and g1 itself is passed as the per-pixel reference. The long run's program 258 (seed 0): the side was lowered twice, once on a copy, and the copy lost what the per-pixel pass knew of the call by its identity, so g1 was copied too and its write-back undid the inout's (a silent Blink miscompile of the new ?: and && / || lowering; fixed: the tree is lowered once, a copy only tried)"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 993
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
const int K3[3] = int[3](47, 10, 91);
float g1 = -0.375;

int h2(inout float a3) {
    a3 = 1.875 + g1;
    return 1;
}

vec3 plate(vec2 uv) {
    vec3 col = vec3(1.0);
    int k11 = 0;
    while (k11 < 3 && (h2(g1) > 2)) {
        k11++;
    }
    col += vec3(g1) * 0.0625;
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
