#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 904,
  "TITLE": "Matrices, structs and arrays",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "mat2, mat3, mat4 products both ways, nested structs, arrays by constant and loop index"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 904,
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
uniform float p_angle;  // {"LABEL": "turn °", "DEFAULT": 35, "MIN": -180, "MAX": 180}

const float AGG_W[4] = float[4](0.1, 0.2, 0.3, 0.4);

struct AggRay { vec3 o; vec3 d; };
struct AggPair { AggRay ray; float w; int k; };

mat3 agg_rz(float a){
    float c = cos(a), s = sin(a);
    return mat3(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0);
}

AggPair agg_make(vec2 uv){
    float w[2] = float[2](uv.x, uv.y);
    return AggPair(AggRay(vec3(uv, 0.0), normalize(vec3(uv - 0.5, 1.0))), w[1], 3);
}

vec3 plate(vec2 uv){
    float a = radians(p_angle);
    mat2 r2 = mat2(cos(a), sin(a), -sin(a), cos(a));
    mat2 r4 = r2 * r2;                          // a product of matrices
    vec2 p = r4 * (uv - 0.5) + (uv - 0.5) * r2; // M v and v M
    mat3 m3 = agg_rz(a) * mat3(1.0);
    vec3 q = m3 * vec3(p, 1.0);
    vec3 col0 = m3[0];                          // a column by constant index
    mat4 m4 = mat4(2.0);
    vec4 h = m4 * vec4(q, 1.0) * 0.25;
    AggPair pr = agg_make(uv);
    pr.ray.o.z = pr.w * 0.5;                    // a field of a field, through a swizzle
    float acc = 0.0;
    for (int i = 0; i < AGG_W.length(); i++) acc += AGG_W[i] * float(i + pr.k);
    return clamp(vec3(h.x + 0.5, 0.25 + 0.25 * sin(3.0 * q.y + col0.x) + pr.ray.o.z, acc * 0.2), 0.0, 1.0);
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
