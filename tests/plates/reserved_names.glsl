#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 970,
  "TITLE": "Names the ports keep for themselves",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "functions named like the ports' forma_ helpers (forma_mod, forma_f2bits, forma_clamp) beside the builtins they lower, a forma_ struct, field and global, and names each target keeps: GLSL 4.60 and Vulkan (sampler, precise, texture2D, textureCube, samplerShadow), TouchDesigner (TDDither), WGSL (let, loop, var, fn), C++ and Blink (new, local), as a struct, its fields, globals, params and locals"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 970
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

float forma_mod(float a, float b) { return a * 0.5 + b; }
int forma_f2bits(float x) { return int(x * 10.0); }
float forma_clamp(float x, float a, float b) { return x + a + b; }
struct textureCube { float sampler; float loop; };
float sampler = 0.25;
textureCube texture2D[2] = textureCube[2](textureCube(0.1, 0.2), textureCube(0.3, 0.4));
float precise(float samplerShadow, textureCube let) { return samplerShadow * 0.5 + let.loop; }
float TDDither(float fn) { float new = fn * 0.5; return new; }
struct forma_S { float forma_v; };
forma_S forma_g = forma_S(0.3);

vec3 plate(vec2 uv) {
    float local = mod(uv.x * 3.0, 1.0);
    int hi = floatBitsToInt(uv.y) > 0 ? 1 : 0;
    float c = clamp(uv.y, 0.2, 0.8);
    textureCube var = texture2D[1];
    var.sampler += local;
    float r = forma_mod(local, c) * 0.5;
    float g = float(forma_f2bits(uv.y) + hi) * 0.1 + sampler;
    float b = precise(forma_clamp(uv.x, 0.1, 0.0), var) + p_gain * 0.1 + TDDither(var.sampler);
    forma_g.forma_v += r * 0.25;
    return vec3(r, g + forma_g.forma_v * 0.1, b);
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
