#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 150,
  "TITLE": "Gabor noise",
  "ORDER": "NOISE / SPARSE CONVOLUTION / GABOR KERNEL",
  "CREDIT": "Ares Lagae, Sylvain Lefebvre, George Drettakis & Philip Dutré, 2009",
  "SOURCE": "A. Lagae, S. Lefebvre, G. Drettakis, P. Dutré, \"Procedural noise using sparse Gabor convolution\", ACM Transactions on Graphics 28(3), 2009, article 54, doi:10.1145/1531326.1531360",
  "STANDING": "Written from the published mathematics, not adapted from any code.",
  "FORMULA": [
    "n(x) = Σᵢ wᵢ g(x − xᵢ), impulses xᵢ at random in each cell, weights wᵢ ∈ [−1, 1]",
    "g(x) = exp(−π a² |x|²) · cos(2π F₀ (x · ω₀)), ω₀ = (cos θ, sin θ)",
    "cells of the kernel's radius r = √(−ln 0.05 / π) / a; each seeded by an exact uint32 hash",
    "impulses from the paper's generator xₖ₊₁ = 3039177861 · xₖ mod 2³²"
  ],
  "PALETTE": "NOISE",
  "PHASE": 0.2841,
  "CHECK": {
    "DRAWS": 10,
    "SEED": 150,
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

// The plate's params: the page sets each from its slider; the comment is the
// metadata (ISF's INPUTS keys; NAME and TYPE are the declaration's own).
uniform float p_a;        // {"LABEL": "a — bandwidth of the Gaussian, per card width", "DEFAULT": 9.0, "MIN": 4.0, "MAX": 20.0}
uniform float p_freq;     // {"LABEL": "F₀ — frequency of the harmonic, per card width", "DEFAULT": 14.0, "MIN": 4.0, "MAX": 30.0}
uniform float p_angle;    // {"LABEL": "θ — orientation of the harmonic °", "DEFAULT": 30, "MIN": -90, "MAX": 90}
uniform float p_density;  // {"LABEL": "impulses per cell", "DEFAULT": 12, "MIN": 2, "MAX": 24}
uniform float p_seed;     // {"LABEL": "seed", "DEFAULT": 7, "MIN": 0, "MAX": 1000}

// Every helper is gabor_ prefixed, so this plate composes with any other.

// An exact uint32 hash of a cell (a multiply-xorshift finaliser): the seed of
// the cell's impulses, the same bits on the page, in TouchDesigner and in Nuke.
uint gabor_hash(uint x){
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

// The paper's generator: multiply by 3039177861 modulo 2^32, read back in [0, 1).
float gabor_uniform(inout uint state){
    state *= 3039177861u;
    return float(state) / 4294967296.0;
}

// One cell's impulses, seen from x, which is relative to the cell's corner.
float gabor_cell(ivec2 cell, vec2 x, float r, float a, vec2 w0, float f0){
    uint seed = gabor_hash(uint(cell.x) * 73856093u ^ uint(cell.y) * 19349663u ^ uint(p_seed));
    uint state = seed == 0u ? 1u : seed;
    float n = floor(p_density + 0.5);
    float sum = 0.0;
    // 24 is p_density's own ceiling
    for (int i = 0; i < 24; i++){
        if (float(i) >= n) break;
        vec2 xi = vec2(gabor_uniform(state), gabor_uniform(state)) * r;
        float wi = gabor_uniform(state) * 2.0 - 1.0;
        vec2 d = x - xi;
        float g = exp(-3.14159265 * a * a * dot(d, d)) * cos(6.28318531 * f0 * dot(d, w0));
        sum += wi * g;
    }
    return sum;
}

vec3 plate(vec2 uv){
    float asp = u_res.x / u_res.y;
    vec2 x = vec2(uv.x * asp, uv.y);
    float a = p_a;
    float f0 = p_freq;
    float th = radians(p_angle);
    vec2 w0 = vec2(cos(th), sin(th));
    // the kernel is truncated where the Gaussian falls to 0.05, and the cells are
    // that radius, so only the 3 x 3 cells around x can reach it
    float r = sqrt(-log(0.05) / 3.14159265) / a;
    vec2 g = x / r;
    ivec2 c0 = ivec2(floor(g));
    float n = 0.0;
    for (int j = -1; j <= 1; j++){
        for (int i = -1; i <= 1; i++){
            ivec2 c = c0 + ivec2(i, j);
            n += gabor_cell(c, x - vec2(c) * r, r, a, w0, f0);
        }
    }
    // the variance of the sum is (impulses per unit area) / (4 a^2), per the paper
    float lambda = floor(p_density + 0.5) / (r * r);
    float sigma = sqrt(lambda / (4.0 * a * a));
    float v = clamp(0.5 + 0.5 * n / (3.0 * sigma), 0.0, 1.0);
    return ramp(v);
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
