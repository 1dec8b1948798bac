#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 148,
  "TITLE": "Mandelbulb",
  "ORDER": "FRACTALS / ESCAPE TIME / TRIPLEX POWER",
  "CREDIT": "Daniel White & Paul Nylander, 2007–2009 · after Rudy Rucker, 1988",
  "SOURCE": "https://ff1.fractalforums.org/index.php?topic=742.0",
  "STANDING": "Written from the published mathematics, not adapted from any code.",
  "FORMULA": [
    "vₖ₊₁ = vₖⁿ + c, v₀ = 0, c ∈ ℝ³",
    "vⁿ = rⁿ(cos nθ·cos nφ, sin nθ·cos nφ, −sin nφ), r = |v|",
    "θ = atan2(y, x), φ = atan(z / √(x²+y²)), n = 8",
    "dr → n·rⁿ⁻¹·dr + 1, d = r·ln r / (2·dr) — heuristic, not a bound",
    "sphere trace: t → t + 0.75·d(o + t·û), n̂ = ∇d / |∇d|"
  ],
  "PALETTE": "FRACTALS",
  "PHASE": 0.3758,
  "CHECK": {
    "SWEEP": {"p_power": [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]},
    "DRAWS": 9,
    "SEED": 148,
    "JITTER": ["p_elev", "p_az", "p_lightaz", "p_iter", "p_steps"]
  },
  "BACKGROUND": [4, 6, 10],
  "PAGE": {
    "SWIFTSHADER": {
      "THRESHOLDS": {
        "mean": {"VALUE": 1.0, "WHY": "SwiftShader's own sin, cos, asin and acos, within what GLSL ES asks but not what Mesa gives: against moderngl they err by a median 760 ulps (up to 1.9e-4 absolute) for sin and cos and 2060 for asin (forma bench --page prints the probe); ANGLE over Mesa's GL draws this plate bit for bit as moderngl does, at every tuple, at the default thresholds, so the page's source is the reference and no port can follow one renderer's approximations. The triplex map raises sin and cos of n·θ and n·φ through up to 16 iterations and the normal is a finite difference of the estimate, so those errors reach the surface's shading: measured worst mean 0.857 levels at 1 of 20 tuples."},
        "ch>1": {"VALUE": 18.0, "WHY": "The same shading, spread over the lit surface: worst 15.05 % of channels over one level."},
        "px>16": {"VALUE": 1.5, "WHY": "The same, at crevices and the silhouette where a step lands elsewhere: worst 1.27 % of pixels over 16 levels."}
      }
    }
  },
  "QUALITY": {
    "DIALS": {"p_relax": [1.0, 0.85, 0.75, 0.6, 0.5], "p_steps": [64, 96, 128, 160, 192],
              "p_iter": [4, 6, 8, 12, 16]},
    "QUICK": {"p_relax": [1.0, 0.5], "p_steps": [96]},
    "REFERENCE": {"p_relax": 0.25, "p_steps": 2400, "p_iter": 24},
    "DEPTH": "bulb_march"
  },
  "STRESS": {
    "EDGES": [
      {"NAME": "straight down the pole", "SET": {"p_elev": 90}},
      {"NAME": "straight up the pole", "SET": {"p_elev": -90}},
      {"NAME": "on the equator", "SET": {"p_elev": 0}},
      {"NAME": "power 2", "SET": {"p_power": 2}},
      {"NAME": "power 12", "SET": {"p_power": 12}},
      {"NAME": "iteration ceiling 4", "SET": {"p_iter": 4}},
      {"NAME": "iteration ceiling 16", "SET": {"p_iter": 16}}
    ]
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
uniform float p_power;    // {"LABEL": "n — power of the triplex map", "DEFAULT": 8, "MIN": 2, "MAX": 12}
uniform float p_elev;     // {"LABEL": "view elevation °", "DEFAULT": 22, "MIN": -75, "MAX": 75}
uniform float p_az;       // {"LABEL": "view azimuth °", "DEFAULT": 28, "MIN": -180, "MAX": 180}
uniform float p_lightaz;  // {"LABEL": "key light azimuth °", "DEFAULT": -36, "MIN": -180, "MAX": 180}
uniform float p_iter;     // {"LABEL": "iteration ceiling", "DEFAULT": 12, "MIN": 4, "MAX": 16}
uniform float p_steps;    // {"LABEL": "march step budget", "DEFAULT": 160, "MIN": 48, "MAX": 192}
uniform float p_relax;    // {"LABEL": "relaxation: the share of each estimate a step takes", "DEFAULT": 0.75, "MIN": 0.5, "MAX": 1}

// Scene switches: each is on as the page runs it; a port can be made without one
// (forma port --off NAME), which removes its code rather than multiplying it by zero.
const bool BULB_SHADOW = true;      // {"FEATURE": "shadow", "LABEL": "soft shadow toward the key (Hart 1996, sec. 5)"}
const bool BULB_OBSCURANCE = true;  // {"FEATURE": "obscurance", "LABEL": "ambient obscurance (Zhukov et al. 1998)"}
const bool BULB_SPECULAR = true;    // {"FEATURE": "specular", "LABEL": "halfway-vector specular (Blinn 1977)"}

// The camera's distance in containment radii, so every power frames itself: at 2.6
// the solid fills the frame with no air, at 3.2 it sits small; 2.9 reads whole with
// ink around it. forma bench prices it against 2.6, 3.1 and 3.4, as the seed did.
const float BULB_FRAMING = 2.9;

// The same march, at the canvas own backing resolution and in one pass.
// Every helper is bulb_ prefixed and nothing is declared at file scope, so
// a composition of this plate with itself still links.
float bulb_de(vec3 pos, out float trap){
    float n = floor(p_power + 0.5);
    float it = floor(p_iter + 0.5);
    vec3 v = pos;
    float dr = 1.0;
    float r = length(v);
    float mn = r;
    // 16 is the declared ceiling of p_iter -- mandelbrot fashion: a constant
    // loop bound at the slider own maximum, breaking on the live value.
    for (int i = 0; i < 16; i++){
        if (float(i) >= it) break;
        if (r > 4.0) break;
        float rho = sqrt(v.x * v.x + v.y * v.y);
        // The two degenerate directions, handled without an epsilon: on the
        // vertical axis the azimuth is 0 by convention, and at r = 0 the radius
        // factor is 0 so the direction cannot matter. A ray meets neither exactly
        // in practice; tests/test_maps.py evaluates this estimate on both, on GL.
        float axis = rho > 0.0 ? 0.0 : 1.0;
        float orig = r > 0.0 ? 0.0 : 1.0;
        float azx = (v.x + axis) / (rho + axis);
        float azy = v.y / (rho + axis);
        float elx = rho / (r + orig);
        float ely = v.z / (r + orig);
        // de Moivre: n complex multiplies give cos(n.theta), sin(n.theta) and
        // cos(n.phi), sin(n.phi) with no trigonometry at all, and r^n alongside.
        // 12 is p_power's own ceiling.
        float cn = 1.0;
        float sn = 0.0;
        float cm = 1.0;
        float sm = 0.0;
        float rn = 1.0;
        for (int j = 0; j < 12; j++){
            if (float(j) >= n) break;
            float pa = cn * azx - sn * azy;
            sn = cn * azy + sn * azx;
            cn = pa;
            float pb = cm * elx - sm * ely;
            sm = cm * ely + sm * elx;
            cm = pb;
            rn *= r;
        }
        dr = n * (rn / (r + orig)) * dr + 1.0;
        v = vec3(rn * cn * cm, rn * sn * cm, -rn * sm) + pos;
        r = length(v);
        mn = min(mn, r);
    }
    trap = mn;
    // Log near 1: an orbit that never escaped can end at r <= 1, and the max keeps
    // the log positive and the estimate tiny, so the march stops there as it should.
    // GLSL ES lets log err by 2^-21 absolute near 1, which swamps log r within about
    // 1e-3 of 1; measured (forma bench mandelbulb, the hazards rows): no estimate of
    // the 868,000 a card frame makes ends there, and the error flips no decision.
    return 0.5 * r * log(max(r, 1.0000001)) / dr;
}

float bulb_bound(float n){ return pow(2.0, 1.0 / (n - 1.0)); }

float bulb_eps(float tt, float pxa){ return max(2.0e-6, 0.30 * tt * pxa); }

float bulb_march(vec3 ro, vec3 rd, float t0, float t1, float pxa, out float trap){
    float tt = t0, hit = -1.0;
    trap = 0.0;
    for (int i = 0; i < 192; i++){
        if (float(i) >= p_steps) break;
        float tr;
        float d = bulb_de(ro + rd * tt, tr);
        if (d < bulb_eps(tt, pxa)){ trap = tr; hit = tt; break; }
        // The estimate is a heuristic, not a bound, so a step takes only a share
        // of it (0.75 in the published lineage); forma bench prices the share.
        tt += d * p_relax;
        if (tt > t1) break;
    }
    return hit;
}

// Central differences subtract two estimates that agree to about 2e|grad d|, so
// float32 loses digits as e shrinks. At e = 1.2 tolerances it is harmless: measured
// against float64, the float32 normal is within 0.023 degrees at the 99th
// percentile, at the card and at the drawer (forma bench mandelbulb, hazards rows).
vec3 bulb_normal(vec3 pos, float e){
    float tr;
    float gx = bulb_de(pos + vec3(e, 0.0, 0.0), tr) - bulb_de(pos - vec3(e, 0.0, 0.0), tr);
    float gy = bulb_de(pos + vec3(0.0, e, 0.0), tr) - bulb_de(pos - vec3(0.0, e, 0.0), tr);
    float gz = bulb_de(pos + vec3(0.0, 0.0, e), tr) - bulb_de(pos - vec3(0.0, 0.0, e), tr);
    return normalize(vec3(gx, gy, gz));
}

float bulb_shadow(vec3 pos, vec3 l, float t0, float t1){
    float k = 1.0, tt = t0;
    for (int i = 0; i < 16; i++){
        float tr;
        float d = bulb_de(pos + l * tt, tr);
        if (d < 2.0e-6){ k = 0.0; break; }
        k = min(k, 11.0 * d / tt);
        tt += d * 0.75;
        if (tt > t1) break;
    }
    return clamp(k, 0.0, 1.0);
}

float bulb_obscurance(vec3 pos, vec3 n, float e, float R){
    vec3 u0 = vec3(0.0, 0.0, 1.0);
    if (abs(n.z) > 0.9) u0 = vec3(1.0, 0.0, 0.0);
    vec3 tg = normalize(cross(n, u0));
    vec3 bt = cross(n, tg);
    float sum = 0.0;
    for (int i = 0; i < 4; i++){
        float fi = (float(i) + 0.5) / 4.0;
        float rr = sqrt(fi), ph = float(i) * 2.39996323;
        vec3 d = normalize(tg * (rr * cos(ph)) + bt * (rr * sin(ph)) + n * sqrt(max(0.0, 1.0 - fi)));
        float tt = 2.0 * e, hit = R;
        for (int q = 0; q < 6; q++){
            float tr;
            float dd = bulb_de(pos + d * tt, tr);
            if (dd < e){ hit = tt; break; }
            tt += max(dd, e);
            if (tt >= R){ hit = R; break; }
        }
        sum += min(1.0, hit / R);
    }
    return sum / 4.0;
}

vec3 plate(vec2 uv){
    float DEG = 0.017453292519943295;
    float htan = 0.4142135623730951; // tan of half a 45 degree field
    float n = floor(p_power + 0.5);
    float bound = bulb_bound(n);
    float dist = bound * BULB_FRAMING;
    float az = p_az * DEG, el = p_elev * DEG;
    vec3 ro = vec3(dist * cos(el) * cos(az), dist * cos(el) * sin(az), dist * sin(el));
    vec3 fw = -ro / dist;
    // The world up axis is the map own polar axis, so the poles the theory
    // warns about are the top and bottom of the frame.
    // The right axis is the horizontal normal to the view, (-sin az, cos az, 0)
    // at every elevation; it was normalize(vec3(fw.y, -fw.x, 0.0)), which is the
    // same below the poles but at +-90 degrees normalises rounding noise (cos 90
    // degrees is -4.4e-8 in float32, 6e-17 in float64), so the frame's roll was
    // set by rounding: forma stress measured a mean of 20 levels between float32
    // and float64 looking straight down the pole. Written out, it is exact.
    vec3 rt = vec3(-sin(az), cos(az), 0.0);
    vec3 up = cross(rt, fw);
    float la = p_lightaz * DEG;
    vec3 kc = vec3(sin(la) * 0.7762, 0.6305, -cos(la) * 0.7762);
    vec3 key = rt * kc.x + up * kc.y + fw * kc.z;
    vec3 fil = rt * 0.9048 + up * -0.2088 + fw * -0.3712;
    float asp = u_res.x / u_res.y;
    float pxa = 2.0 * htan / u_res.y;
    float sx = uv.x * 2.0 - 1.0, sy = 1.0 - uv.y * 2.0;
    vec3 rd = normalize(fw + rt * (sx * htan * asp) + up * (sy * htan));
    vec3 col = vec3(4.0, 6.0, 10.0) / 255.0;
    float bq = dot(ro, rd);
    float cq = dot(ro, ro) - bound * bound;
    float disc = bq * bq - cq;
    if (disc > 0.0){
        float sq = sqrt(disc);
        float t0 = max(0.0, -bq - sq), t1 = -bq + sq;
        if (t1 > 0.0){
            float trap;
            float th = bulb_march(ro, rd, t0, t1, pxa, trap);
            if (th > 0.0){
                vec3 pos = ro + rd * th;
                float e = bulb_eps(th, pxa);
                vec3 nm = bulb_normal(pos, 1.2 * e);
                float ndl = max(0.0, dot(nm, key));
                // without the shadow the key reaches every point that faces it
                float sh = 1.0;
                if (BULB_SHADOW) {
                    sh = 0.0;
                    if (ndl > 0.0) sh = bulb_shadow(pos + nm * (3.0 * e), key, 3.0 * e, bound * 2.0);
                }
                float ndf = max(0.0, dot(nm, fil));
                // without the obscurance the ambient term is unoccluded
                float ao = 1.0;
                if (BULB_OBSCURANCE) ao = bulb_obscurance(pos, nm, e, 0.09 * bound);
                // trap^(n-1)/2 is the closest approach measured on the escape
                // criterion own scale, so the colouring means the same thing at
                // every power rather than needing a window measured at one.
                vec3 al = ramp(0.82 + 0.30 * clamp(pow(trap, n - 1.0) * 0.5, 0.0, 1.0));
                col = al * (0.86 * ndl * sh + 0.18 * ndf)
                    + al * vec3(0.4, 0.6, 1.0) * (0.25 * ao);
                if (BULB_SPECULAR) {
                    vec3 hv = normalize(key - rd);
                    float spec = pow(max(0.0, dot(nm, hv)), 36.0) * ndl * sh;
                    col += vec3(1.0) * (0.30 * spec);
                }
            }
        }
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
