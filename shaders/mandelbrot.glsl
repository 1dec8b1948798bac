#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 101,
  "TITLE": "Mandelbrot",
  "ORDER": "FRACTALS / ESCAPE TIME / COMPLEX POWER",
  "CREDIT": "Benoit Mandelbrot, 1980 · smooth dwell after Linas Vepstas, 1997",
  "SOURCE": "B. B. Mandelbrot, \"Fractal aspects of the iteration of z → λz(1−z) for complex λ and z\", Annals of the New York Academy of Sciences 357, 1980, 249–259, doi:10.1111/j.1749-6632.1980.tb29690.x",
  "STANDING": "Written from the published mathematics, not adapted from any code.",
  "FORMULA": [
    "zₖ₊₁ = zₖᵈ + c, z₀ = 0, c ∈ ℂ, d = 2 the Mandelbrot set, d > 2 a multibrot",
    "escape |z| > 16; smooth dwell ν = k + 1 − log(log|z|) / log d",
    "the view breathes with pingpong(u_t) and the ramp turns with cycle(u_t)"
  ],
  "PALETTE": "FRACTALS",
  "PHASE": 0.1137,
  "QUALITY": {
    "DIALS": {"p_iter": [32, 64, 100, 200, 400]},
    "QUICK": {"p_iter": [64]},
    "REFERENCE": {"p_iter": 2000}
  },
  "CHECK": {
    "DRAWS": 10,
    "SEED": 101,
    "ENDS": true,
    "TIMES": [
      0.0,
      2.5,
      7.25,
      19.0
    ]
  },
  "STRESS": {
    "THRESHOLDS": {
      "mean": {
        "VALUE": 1.25,
        "WHY": "float32 against float64 on the chaotic boundary at high dwell: canonical, TD and Blink deviate from float64 alike (worst mean 1.04-1.06 levels, ch>1 3.3-3.5 %, px>16 2.41-2.48 % at one of 214 cases, measured by forma stress at N = 200), so it is float32's own precision on the set's boundary, not a port: forma check shows the three agree with each other."
      },
      "ch>1": {
        "VALUE": 4.0,
        "WHY": "The same boundary pixels as the mean."
      },
      "px>16": {
        "VALUE": 3.0,
        "WHY": "The same boundary pixels as the mean."
      }
    }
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
uniform float p_power;   // {"LABEL": "d — degree of the map", "DEFAULT": 2, "MIN": 2, "MAX": 6}
uniform float p_cx;      // {"LABEL": "centre, real part", "DEFAULT": -0.6, "MIN": -1.5, "MAX": 0.5}
uniform float p_cy;      // {"LABEL": "centre, imaginary part", "DEFAULT": 0.0, "MIN": -1.0, "MAX": 1.0}
uniform float p_zoom;    // {"LABEL": "zoom, in halvings of the width", "DEFAULT": 0.2, "MIN": 0.0, "MAX": 8.0}
uniform float p_iter;    // {"LABEL": "iteration ceiling", "DEFAULT": 200, "MIN": 32, "MAX": 400}
uniform float p_period;  // {"LABEL": "seconds a colour cycle takes", "DEFAULT": 8, "MIN": 2, "MAX": 30}

// z^d for an integer degree by repeated complex multiplication: no trigonometry, so
// the map is exact to the float arithmetic. 6 is p_power's own ceiling.
vec2 mb_pow(vec2 z, float d) {
    vec2 w = z;
    for (int j = 1; j < 6; j++) {
        if (float(j) >= d) break;
        w = vec2(w.x * z.x - w.y * z.y, w.x * z.y + w.y * z.x);
    }
    return w;
}

vec3 plate(vec2 uv) {
    float d = floor(p_power + 0.5);
    // the view breathes a quarter of a halving in and out, on this plate's phase
    float zoom = p_zoom + 0.25 * pingpong(u_t, 2.0 * p_period);
    float width = 3.0 * exp2(-zoom);
    float asp = u_res.x / u_res.y;
    vec2 c = vec2(p_cx, p_cy) + vec2((uv.x - 0.5) * asp, 0.5 - uv.y) * width;
    vec2 z = vec2(0.0);
    float nu = -1.0;
    // 400 is p_iter's own ceiling: a constant bound, breaking on the live value
    for (int i = 0; i < 400; i++) {
        if (float(i) >= p_iter) break;
        z = mb_pow(z, d) + c;
        float r2 = dot(z, z);
        if (r2 > 256.0) {
            // log|z| > log 16, so the double log is taken well away from log 1 = 0
            nu = float(i) + 1.0 - log(0.5 * log(r2)) / log(d);
            break;
        }
    }
    vec3 col = vec3(4.0, 6.0, 10.0) / 255.0;
    if (nu >= 0.0) {
        float t = fract(sqrt(nu) * 0.11 + cycle(u_t, p_period));
        // Fade into the set's own colour as the dwell nears the ceiling. The ceiling is
        // a cut, not a fact about the set: a point escaping at dwell 199 of 200 and one
        // that never escapes are neighbours on the boundary, and float rounding moves
        // a pixel across that cut between renderers. Faded, the cut is invisible and
        // the two paths agree; unfaded it measured 0.065 % of pixels > 16 levels apart.
        float fade = smoothstep(0.0, 6.0, nu) * (1.0 - smoothstep(0.5 * p_iter, p_iter, nu));
        col = mix(col, ramp(0.75 + 0.5 * t), fade);
    }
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
