#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 152,
  "TITLE": "Signed distance scene",
  "ORDER": "GEOMETRY / IMPLICIT SURFACES / SPHERE TRACING",
  "CREDIT": "John C. Hart, 1996 · after Hart, Sandin & Kauffman, 1989",
  "SOURCE": "J. C. Hart, \"Sphere tracing: a geometric method for the antialiased ray tracing of implicit surfaces\", The Visual Computer 12(10), 1996, 527–545, doi:10.1007/s003710050084",
  "STANDING": "Written from the published mathematics, not adapted from any code.",
  "FORMULA": [
    "f(x) = min over the objects of their signed distances: a floor, a rounded box, a torus, three spheres",
    "each a true distance, so the union is one and the march takes full steps",
    "rotations are 2 x 2 and 3 x 3 matrices, column-major: M·v and v·M = Mᵀ·v both appear"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.4471,
  "QUALITY": {
    "DIALS": {"p_steps": [64, 96, 128, 160]},
    "QUICK": {"p_steps": [64]},
    "REFERENCE": {"p_steps": 160},
    "DEPTH": "sdf_march"
  },
  "CHECK": {
    "DRAWS": 10,
    "SEED": 152,
    "ENDS": true
  },
  "PAGE": {
    "SWIFTSHADER": {
      "THRESHOLDS": {
        "mean": {"VALUE": 0.07, "WHY": "SwiftShader's own sin, cos, asin and acos, within what GLSL ES asks but not what Mesa gives: against moderngl they err by a median 760 ulps (up to 1.9e-4 absolute) for sin and cos and 2060 for asin (forma bench --page prints the probe); ANGLE over Mesa's GL draws this plate bit for bit as moderngl does, at every tuple, at the default thresholds, so the page's source is the reference and no port can follow one renderer's approximations. The turns of the scene's objects are sines and cosines: measured worst mean 0.053 levels at 1 of 11 tuples, at edges."},
        "ch>1": {"VALUE": 0.8, "WHY": "The same edges: worst 0.61 % of channels over one level."}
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
uniform float p_spin;     // {"LABEL": "box turn about the vertical °", "DEFAULT": 30, "MIN": -180, "MAX": 180}
uniform float p_tilt;     // {"LABEL": "torus tilt °", "DEFAULT": 55, "MIN": -90, "MAX": 90}
uniform float p_elev;     // {"LABEL": "view elevation °", "DEFAULT": 18, "MIN": 5, "MAX": 60}
uniform float p_az;       // {"LABEL": "view azimuth °", "DEFAULT": 20, "MIN": -180, "MAX": 180}
uniform float p_lightaz;  // {"LABEL": "key light azimuth °", "DEFAULT": -40, "MIN": -180, "MAX": 180}
uniform float p_steps;    // {"LABEL": "march step budget", "DEFAULT": 96, "MIN": 64, "MAX": 160}

// Scene switches: each is on as the page runs it; a port can be made without one
// (forma port --off NAME), which removes its code rather than multiplying it by zero.
const bool SDF_SHADOW = true;  // {"FEATURE": "shadow", "LABEL": "soft shadow toward the key (Hart 1996, sec. 5)"}
const bool SDF_FOG = true;     // {"FEATURE": "fog", "LABEL": "distance fog"}

// Every helper is sdf_ prefixed, so this plate composes with any other.
const float SDF_DEG = 0.017453292519943295;
const float SDF_RADII[3] = float[3](0.32, 0.42, 0.26);    // the spheres, by index
const vec3 SDF_TINTS[4] = vec3[4](vec3(0.85, 0.3, 0.25), vec3(0.25, 0.55, 0.85),
                                  vec3(0.9, 0.75, 0.3), vec3(0.5, 0.8, 0.45));

// What a distance query returns: how far, and which object.
struct SdfHit {
    float d;
    int id;
};

// The nearer of two hits; b on a tie, as a.d < b.d ? a : b would give, which WebGL
// refuses on a struct.
SdfHit sdf_union(SdfHit a, SdfHit b){
    if (!(a.d < b.d)) a = b;
    return a;
}

// A turn of the plane; GLSL is column-major, so these are the columns (c, s), (-s, c).
mat2 sdf_rot(float a){
    float c = cos(a), s = sin(a);
    return mat2(c, s, -s, c);
}

float sdf_box(vec3 p, vec3 b, float r){
    vec3 q = abs(p) - b;
    return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0) - r;
}

float sdf_torus(vec3 p, vec2 t){
    vec2 q = vec2(length(p.xz) - t.x, p.y);
    return length(q) - t.y;
}

SdfHit sdf_scene(vec3 p){
    SdfHit h = SdfHit(p.y + 0.75, 0);
    // the box turns about the vertical: a swizzle written through a 2 x 2 product
    vec3 q = p - vec3(-1.1, 0.0, 0.0);
    q.xz = sdf_rot(p_spin * SDF_DEG) * q.xz;
    h = sdf_union(h, SdfHit(sdf_box(q, vec3(0.45), 0.06), 1));
    // the torus tilts about x: v * M, the transpose, turns the other way
    vec3 r = p - vec3(1.1, 0.1, 0.0);
    r.yz = r.yz * sdf_rot(p_tilt * SDF_DEG);
    h = sdf_union(h, SdfHit(sdf_torus(r, vec2(0.55, 0.16)), 2));
    // the spheres, from an array read with the loop's index
    for (int i = 0; i < 3; i++){
        vec3 c = vec3(float(i - 1) * 0.95, SDF_RADII[i] - 0.75, 1.25);
        h = sdf_union(h, SdfHit(length(p - c) - SDF_RADII[i], 3));
    }
    return h;
}

// The march: a while loop that returns from inside itself.
float sdf_march(vec3 ro, vec3 rd, out int id){
    float t = 0.0;
    int i = 0;
    id = -1;
    while (i < 160){
        if (float(i) >= p_steps) break;
        SdfHit h = sdf_scene(ro + rd * t);
        if (h.d < 0.0005 * t){
            id = h.id;
            return t;
        }
        t += h.d;
        if (t > 24.0) return -1.0;
        i++;
    }
    return -1.0;
}

vec3 sdf_normal(vec3 p){
    float e = 0.0008;
    vec3 n;
    n.x = sdf_scene(p + vec3(e, 0.0, 0.0)).d - sdf_scene(p - vec3(e, 0.0, 0.0)).d;
    n.y = sdf_scene(p + vec3(0.0, e, 0.0)).d - sdf_scene(p - vec3(0.0, e, 0.0)).d;
    n.z = sdf_scene(p + vec3(0.0, 0.0, e)).d - sdf_scene(p - vec3(0.0, 0.0, e)).d;
    return normalize(n);
}

// Hart's soft shadow, as a do ... while.
float sdf_shadow(vec3 p, vec3 l){
    float k = 1.0, t = 0.03;
    int n = 0;
    do {
        float d = sdf_scene(p + l * t).d;
        k = min(k, 10.0 * d / t);
        t += clamp(d, 0.02, 0.4);
        n++;
    } while (n < 32 && t < 8.0 && k > 0.001);
    return clamp(k, 0.0, 1.0);
}

// A chain of early returns and a switch: the material of each object.
vec3 sdf_albedo(int id, vec3 p){
    if (id < 0) return vec3(0.0);
    if (id == 0){
        // The floor's checker, steep but continuous: a hard-edged one (floor and mod)
        // put its edges on pixel centres when the view looks down an axis (azimuth
        // +-180), where rounding flipped whole squares between float32 and float64
        // (forma stress: 0.14 % of pixels over 16 levels on every float32 path).
        float k = 0.5 + 0.5 * clamp(8.0 * sin(6.2831853 * p.x) * sin(6.2831853 * p.z), -1.0, 1.0);
        return mix(vec3(0.32), vec3(0.52), k);
    }
    switch (id){
    case 1:
        return SDF_TINTS[0];
    case 2:
        return SDF_TINTS[1];
    default:
        break;
    }
    return ramp(0.55 + 0.25 * sin(p.x * 3.0 + p.z));
}

// Fog that thickens with distance, applied in place.
void sdf_fog(inout vec3 col, float t, vec3 bg){
    col = mix(col, bg, 1.0 - exp(-0.012 * t * t));
}

vec3 plate(vec2 uv){
    float az = p_az * SDF_DEG, el = p_elev * SDF_DEG;
    float dist = 5.2;
    vec3 ro = vec3(dist * cos(el) * sin(az), dist * sin(el), dist * cos(el) * cos(az));
    vec3 fw = normalize(vec3(0.0, -0.1, 0.0) - ro);
    vec3 rt = normalize(cross(fw, vec3(0.0, 1.0, 0.0)));
    vec3 up = cross(rt, fw);
    // the camera's frame as a 3 x 3 matrix built from its columns: M * v
    mat3 cam = mat3(rt, up, fw);
    float asp = u_res.x / u_res.y;
    vec2 s = vec2((uv.x * 2.0 - 1.0) * asp, 1.0 - uv.y * 2.0);
    vec3 rd = normalize(cam * vec3(s * 0.45, 1.0));
    vec3 bg = vec3(0.05, 0.06, 0.08) + vec3(0.06, 0.07, 0.1) * (1.0 - uv.y);
    int id;
    float t = sdf_march(ro, rd, id);
    if (t < 0.0) return bg;
    vec3 p = ro + rd * t;
    vec3 n = sdf_normal(p);
    float la = p_lightaz * SDF_DEG;
    vec3 key = normalize(vec3(sin(la), 0.9, cos(la)));
    float ndl = max(0.0, dot(n, key));
    float sh = 1.0;
    if (SDF_SHADOW) sh = ndl > 0.0 ? sdf_shadow(p + n * 0.002, key) : 0.0;
    vec3 col = sdf_albedo(id, p) * (0.85 * ndl * sh + 0.15 + 0.1 * n.y);
    if (SDF_FOG) sdf_fog(col, t, bg);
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
