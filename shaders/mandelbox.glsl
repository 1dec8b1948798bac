#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 149,
  "TITLE": "Mandelbox",
  "ORDER": "FRACTALS / ESCAPE TIME / FOLDS",
  "CREDIT": "Tom Lowe, 2010",
  "SOURCE": "https://ff1.fractalforums.org/index.php?topic=2785.0",
  "STANDING": "Written from the published mathematics, not adapted from any code.",
  "FORMULA": [
    "v → s·fold(v) + c; box fold: each coordinate beyond ±1 is reflected back",
    "sphere fold: |v| < ½ → v·4; |v| < 1 → v / |v|²; dr → |s|·dr·(fold's factor) + 1",
    "d = |v| / |dr| — a Lipschitz bound, since every factor is a similarity",
    "sphere trace at full steps: t → t + d(o + t·û), n̂ = ∇d / |∇d|"
  ],
  "PALETTE": "FRACTALS",
  "PHASE": 0.6412,
  "QUALITY": {
    "DIALS": {"p_steps": [96, 128, 160, 192], "p_iter": [6, 8, 10, 12, 14]},
    "QUICK": {"p_steps": [96], "p_iter": [6]},
    "REFERENCE": {"p_steps": 2400, "p_iter": 20},
    "DEPTH": "mbox_march"
  },
  "CHECK": {
    "DRAWS": 10,
    "SEED": 149,
    "ENDS": true
  },
  "PAGE": {
    "SWIFTSHADER": {
      "THRESHOLDS": {
        "mean": {"VALUE": 0.45, "WHY": "SwiftShader's own sin, cos, asin and acos, within what GLSL ES asks but not what Mesa gives: against moderngl they err by a median 760 ulps (up to 1.9e-4 absolute) for sin and cos and 2060 for asin (forma bench --page prints the probe); ANGLE over Mesa's GL draws this plate bit for bit as moderngl does, at every tuple, at the default thresholds, so the page's source is the reference and no port can follow one renderer's approximations. The view's rotation and the light are sines and cosines, and the folds amplify a moved ray into a moved hit: measured worst mean 0.347 levels at 1 of 11 tuples."},
        "ch>1": {"VALUE": 7.0, "WHY": "The same, over the folded surface: worst 5.62 % of channels over one level."},
        "px>16": {"VALUE": 0.65, "WHY": "The same, at fold edges: worst 0.50 % of pixels over 16 levels."}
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
uniform float p_scale;    // {"LABEL": "s — scale of the map", "DEFAULT": 2.0, "MIN": 1.8, "MAX": 3.0}
uniform float p_elev;     // {"LABEL": "view elevation °", "DEFAULT": 28, "MIN": -60, "MAX": 60}
uniform float p_az;       // {"LABEL": "view azimuth °", "DEFAULT": 35, "MIN": -180, "MAX": 180}
uniform float p_lightaz;  // {"LABEL": "key light azimuth °", "DEFAULT": -30, "MIN": -180, "MAX": 180}
uniform float p_iter;     // {"LABEL": "iteration ceiling", "DEFAULT": 10, "MIN": 6, "MAX": 14}
uniform float p_steps;    // {"LABEL": "march step budget", "DEFAULT": 160, "MIN": 96, "MAX": 192}

// Scene switches: each is on as the page runs it; a port can be made without one
// (forma port --off NAME), which removes its code rather than multiplying it by zero.
const bool MBOX_SHADOW = true;      // {"FEATURE": "shadow", "LABEL": "soft shadow toward the key (Hart 1996, sec. 5)"}
const bool MBOX_OBSCURANCE = true;  // {"FEATURE": "obscurance", "LABEL": "ambient obscurance (Zhukov et al. 1998)"}

// Every helper is mbox_ prefixed, so this plate composes with the bulb and itself.
// The cube the solid lives in: for s > 1 the orbit of every point outside
// |v|max = 2(s + 1)/(s - 1) escapes, so that is the frame.
float mbox_half(float s){ return 2.0 * (s + 1.0) / (s - 1.0); }

float mbox_de(vec3 pos, out float trap){
    float s = p_scale;
    float it = floor(p_iter + 0.5);
    vec3 v = pos;
    float dr = 1.0;
    float mn = 1.0e9;
    // 14 is p_iter's own ceiling: a constant bound, breaking on the live value
    for (int i = 0; i < 14; i++){
        if (float(i) >= it) break;
        // the box fold: a reflection in each pair of planes at +-1
        v = clamp(v, -1.0, 1.0) * 2.0 - v;
        // the sphere fold: inversion in the unit sphere, linear inside radius 1/2
        float r2 = dot(v, v);
        if (r2 < 0.25){
            v *= 4.0;
            dr *= 4.0;
        } else if (r2 < 1.0){
            v /= r2;
            dr /= r2;
        }
        v = v * s + pos;
        dr = dr * abs(s) + 1.0;
        mn = min(mn, r2);
    }
    trap = mn;
    return length(v) / abs(dr);
}

float mbox_eps(float tt, float pxa){ return max(1.0e-5, 0.5 * tt * pxa); }

float mbox_march(vec3 ro, vec3 rd, float t0, float t1, float pxa, out float trap){
    float tt = t0, hit = -1.0;
    trap = 0.0;
    for (int i = 0; i < 192; i++){
        if (float(i) >= p_steps) break;
        float tr;
        float d = mbox_de(ro + rd * tt, tr);
        if (d < mbox_eps(tt, pxa)){ trap = tr; hit = tt; break; }
        // full steps: the estimate is a bound, so a step cannot pass through
        tt += d;
        if (tt > t1) break;
    }
    return hit;
}

vec3 mbox_normal(vec3 pos, float e){
    float tr;
    float gx = mbox_de(pos + vec3(e, 0.0, 0.0), tr) - mbox_de(pos - vec3(e, 0.0, 0.0), tr);
    float gy = mbox_de(pos + vec3(0.0, e, 0.0), tr) - mbox_de(pos - vec3(0.0, e, 0.0), tr);
    float gz = mbox_de(pos + vec3(0.0, 0.0, e), tr) - mbox_de(pos - vec3(0.0, 0.0, e), tr);
    return normalize(vec3(gx, gy, gz));
}

float mbox_shadow(vec3 pos, vec3 l, float t0, float t1){
    float k = 1.0, tt = t0;
    for (int i = 0; i < 16; i++){
        float tr;
        float d = mbox_de(pos + l * tt, tr);
        if (d < 1.0e-5){ k = 0.0; break; }
        k = min(k, 11.0 * d / tt);
        tt += d;
        if (tt > t1) break;
    }
    return clamp(k, 0.0, 1.0);
}

float mbox_obscurance(vec3 pos, vec3 n, float e, float R){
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
            float dd = mbox_de(pos + d * tt, tr);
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
    float half_ = mbox_half(p_scale);
    float bound = half_ * 1.7320508; // the cube's circumscribed sphere
    float dist = bound * 2.2;
    float az = p_az * DEG, el = p_elev * DEG;
    vec3 ro = vec3(dist * cos(el) * cos(az), dist * cos(el) * sin(az), dist * sin(el));
    vec3 fw = -ro / dist;
    vec3 rt = normalize(vec3(fw.y, -fw.x, 0.0));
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
        float trap;
        float th = mbox_march(ro, rd, t0, t1, pxa, trap);
        if (th > 0.0){
            vec3 pos = ro + rd * th;
            float e = mbox_eps(th, pxa);
            vec3 nm = mbox_normal(pos, 1.2 * e);
            float ndl = max(0.0, dot(nm, key));
            float sh = 1.0;
            if (MBOX_SHADOW){
                sh = 0.0;
                if (ndl > 0.0) sh = mbox_shadow(pos + nm * (3.0 * e), key, 3.0 * e, bound * 2.0);
            }
            float ndf = max(0.0, dot(nm, fil));
            float ao = 1.0;
            if (MBOX_OBSCURANCE) ao = mbox_obscurance(pos, nm, e, 0.05 * half_);
            // the orbit's closest approach to the fold's centre colours the solid
            vec3 al = ramp(0.8 + 0.35 * clamp(sqrt(trap), 0.0, 1.0));
            col = al * (0.86 * ndl * sh + 0.18 * ndf) + al * vec3(0.4, 0.6, 1.0) * (0.25 * ao);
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
