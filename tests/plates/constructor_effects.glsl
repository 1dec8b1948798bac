#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 960,
  "TITLE": "Constructor arguments that are not read",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a column of a matrix constructor and a member of a struct constructor, read constant or at run time, whose other arguments call a function that counts: every argument still runs, in order"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 960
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

uniform float p_gain;  // {"LABEL": "how far each call counts", "DEFAULT": 0.5, "MIN": 0.1, "MAX": 1.0}

struct In { float k; vec2 w; };
struct S { float a; In in_; float b; };
struct M { mat2 m; float k; };

// Each call counts itself: a constructor argument left out of the value read still
// runs, in order, so the count and the order are visible in the image.
float cnt = 0.0;
float bump(float by) { cnt = cnt * p_gain + by; return cnt; }

vec3 plate(vec2 uv) {
    cnt = 0.0;
    vec4 c4 = mat4(uv.x, bump(0.1), 0.0, 0.0, 0.0, bump(0.2), 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, bump(0.3))[0];
    vec3 c3 = mat3(vec3(uv.y), vec3(bump(0.4)), vec3(0.5))[0];
    int i = int(uv.x * 2.0);
    vec2 c2 = mat2(vec2(bump(0.5), uv.x), vec2(uv.y, bump(0.6)))[i];
    float a = S(uv.x, In(bump(0.7), vec2(0.1)), bump(0.8)).a;
    In n = S(0.2, In(uv.y, vec2(bump(0.9))), 0.3).in_;
    float b = S(bump(0.15), In(0.0, vec2(0.0)), uv.y).b;
    vec2 mc = M(mat2(bump(0.35), 0.0, 0.0, uv.x), bump(0.45)).m[1];   // a member's column
    return vec3(c4.x * 0.5 + c3.x * 0.5, c2.x * 0.5 + a * 0.5, n.k * 0.3 + b * 0.3 + cnt * 0.4 + mc.y * 0.1);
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
