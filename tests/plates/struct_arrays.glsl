#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 923,
  "TITLE": "Structs holding arrays",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a struct with a float[3] and a vec2[2] member: built by constructor and member by member, returned, copied, passed whole and its array alone, an element read and written at an index known only at run time, an array of such structs"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 923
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

uniform float p_gain;  // {"LABEL": "gain", "DEFAULT": 0.5, "MIN": 0.0, "MAX": 1.0}

struct W { float w[3]; vec2 at[2]; int n; };

W make(float x) {
    W s;
    s.w[0] = x;
    s.w[1] = x * p_gain;
    s.w[2] = 0.25;
    s.at[0] = vec2(x, 0.1);
    s.at[1] = vec2(0.2, x * x);
    s.n = 2;
    return s;
}

float sum3(float v[3]) { return v[0] + v[1] + v[2]; }

float total(W s) {
    float t = 0.0;
    for (int i = 0; i < 3; i++) t += s.w[i];
    return t + s.at[1].y;
}

vec3 plate(vec2 uv) {
    W a = make(uv.x);
    W b = a;
    int k = int(uv.y * 2.9);
    b.w[k] = uv.y;                 // the element k names, at run time
    b.at[k % 2].x += 0.3;
    W c = W(float[3](0.1, uv.y, 0.3), vec2[2](uv, uv.yx), 1);
    W ws[2] = W[2](a, c);
    int j = uv.x > 0.5 ? 1 : 0;
    float r = total(a) * 0.3 + ws[j].w[k] * 0.2;
    float g = b.w[k] * 0.5 + b.at[0].x * 0.2 + sum3(c.w) * 0.2;
    return vec3(r, g, float(b.n) * 0.1 + ws[1 - j].at[1].x * 0.5 + b.w[1] * 0.2);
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
