#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 1104,
  "TITLE": "Mediump ints",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "no precision for int, so ints are mediump (GLSL ES 3.00 fragment shaders): x * 1000 + y past 16 bits and float() of it past float16; the page's desktop GPUs run mediump ints in 32 bits, and so does every path"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 1104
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

// ints past 16 bits, as a hash's are, and float() of one: ints default to mediump in a
// GLSL ES 3.00 fragment shader, which desktop GPUs run in 32 bits and llvmpipe in 16
vec3 plate(vec2 uv){
    int x = int(uv.x * 318.0);
    int y = int(uv.y * 255.0);
    int n = x * 1000 + y;            // up to 317,254
    float f = float(n) / 318256.0;   // float16 ends at 65504
    return vec3(f, fract(float(n) * 0.001), float(n % 97) / 96.0);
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
