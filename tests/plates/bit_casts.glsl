#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 931,
  "TITLE": "Bit casts",
  "CREDIT": "FORMA test plate",
  "FORMULA": [
    "floatBitsToUint, floatBitsToInt, uintBitsToFloat, intBitsToFloat on ±0 and normal values from 2^-115 to 2^107, a hash of their bits"
  ],
  "PALETTE": "NOISE",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 931,
    "ENDS": true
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

uniform float p_scale;   // {"LABEL": "exponent scale", "DEFAULT": 24, "MIN": 0, "MAX": 30}

// the bits of x as two halves in 0..1, so a wrong bit shows as a wrong colour
vec2 halves(uint b){
    return vec2(float(b >> 16u), float(b & 65535u)) / 65535.0;
}

vec3 plate(vec2 uv){
    // values through ±0 to 2^±107, one a pixel, each made exactly (a whole power of two
    // times a pixel's row), so every path has the same floats and any difference is the
    // casts'. No a * b + c: a compiler may fuse it, rounding once where another rounds
    // twice. No subnormal: llvmpipe flushes them to zero, which GLSL ES allows.
    float n = float(int(uv.x * 64.0) - 32) / 32.0;
    float k = floor(n * p_scale * 3.3219281);
    float v = float(int(uv.y * 256.0) - 128) / 128.0 * exp2(k);
    vec3 p = vec3(v, v * 0.00390625, -v * 256.0);
    uvec3 q = floatBitsToUint(p);
    // a hash of the bits, as PCG-style hashes use them
    q = q * 1664525u + 1013904223u;
    q ^= q >> 16u;
    int i = floatBitsToInt(p.y);
    // back again: the same float, bit for bit
    vec3 back = uintBitsToFloat(floatBitsToUint(p));
    float same = back == p ? 1.0 : 0.0;
    float m = intBitsToFloat((i & 0x007fffff) | 0x3f800000) - 1.0;
    vec2 h = halves(floatBitsToUint(p.x));
    return vec3(float(q.x >> 8u) / 16777215.0, h.x * 0.5 + m * 0.5, h.y * 0.5 + same * 0.5);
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
