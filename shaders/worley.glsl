#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 151,
  "TITLE": "Cellular noise",
  "ORDER": "NOISE / FEATURE POINTS / DISTANCE ORDER",
  "CREDIT": "Steven Worley, 1996",
  "SOURCE": "S. Worley, \"A cellular texture basis function\", Proceedings of SIGGRAPH 96, 1996, 291–294, doi:10.1145/237170.237267",
  "STANDING": "Written from the published mathematics, not adapted from any code.",
  "FORMULA": [
    "one feature point at random in each unit cell of the plane",
    "F₁(x), F₂(x): the distances to the nearest and second-nearest feature point",
    "the cells' walls are F₂ − F₁ = 0; the plate tiles with period P cells"
  ],
  "PALETTE": "NOISE",
  "PHASE": 0.9023,
  "CHECK": {
    "DRAWS": 10,
    "SEED": 151,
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
uniform float p_cells;   // {"LABEL": "cells across the card", "DEFAULT": 7.5, "MIN": 3.0, "MAX": 18.0}
uniform float p_period;  // {"LABEL": "P — the tiling period, in cells", "DEFAULT": 5, "MIN": 2, "MAX": 12}
uniform float p_jitter;  // {"LABEL": "how far a point strays from its cell's centre", "DEFAULT": 0.9, "MIN": 0.0, "MAX": 1.0}
uniform float p_wall;    // {"LABEL": "wall width, in F₂ − F₁", "DEFAULT": 0.06, "MIN": 0.01, "MAX": 0.25}
uniform float p_ox;      // {"LABEL": "offset of the pattern, in cells", "DEFAULT": -3.3, "MIN": -10.0, "MAX": 10.0}

// Every helper is cell_ prefixed, so this plate composes with any other.

// An exact uint32 hash: the same feature points on every path.
uint cell_hash(uint x){
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16u;
    return x;
}

// The feature point of cell c (wrapped into the period, so the pattern tiles),
// relative to the cell's corner. mod of a negative cell index is GLSL's floored
// mod, so cell -1 wraps to P - 1.
vec2 cell_point(ivec2 c, float period){
    vec2 w = mod(vec2(c), period);
    uint h = cell_hash(uint(int(w.x)) * 1664525u + uint(int(w.y)) * 1013904223u);
    vec2 r = vec2(float(h & 65535u), float(h >> 16u)) / 65536.0;
    return vec2(0.5) + (r - 0.5) * p_jitter;
}

// F1 and F2 over the 5 x 5 cells around x. One point a cell puts F1 within the 3 x 3
// block, but with points free to stray to their cell's edge the second-nearest can
// lie two cells away (Worley 1996 notes it); 3 x 3 drew dark fans where it did.
vec2 cell_f12(vec2 x, float period){
    ivec2 c0 = ivec2(floor(x));
    vec2 f = fract(x);
    float f1 = 8.0, f2 = 8.0;
    for (int j = -2; j <= 2; j++){
        for (int i = -2; i <= 2; i++){
            ivec2 o = ivec2(i, j);
            vec2 d = vec2(o) + cell_point(c0 + o, period) - f;
            float dd = length(d);
            if (dd < f1){
                f2 = f1;
                f1 = dd;
            } else if (dd < f2){
                f2 = dd;
            }
        }
    }
    return vec2(f1, f2);
}

vec3 plate(vec2 uv){
    float asp = u_res.x / u_res.y;
    float period = floor(p_period + 0.5);
    vec2 x = vec2(uv.x * asp, uv.y) * p_cells + vec2(p_ox, 0.0);
    vec2 f = cell_f12(x, period);
    float edge = f.y - f.x;
    // the walls: step marks where F2 - F1 falls below the width, smoothstep softens it
    float wall = 1.0 - smoothstep(0.0, p_wall, edge);
    float inside = step(p_wall, edge);
    vec3 body = ramp(0.15 + 0.7 * clamp(f.x, 0.0, 1.0));
    vec3 col = mix(body * (0.55 + 0.45 * inside), vec3(0.04, 0.05, 0.07), wall);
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
