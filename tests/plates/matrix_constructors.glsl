#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 965,
  "TITLE": "Matrix constructor forms",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "mat2(s), mat3(mat4), mat2x3(mat3), mat4(mat2), mat3 from vectors and scalars mixed, mat2(vec4), mat3x2 of vec2s and mat2 of bool, int, float and uint, read column by column"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 965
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

uniform float p_gain;  // {"LABEL": "off-diagonal", "DEFAULT": 0.3, "MIN": -1.0, "MAX": 1.0}

// GLSL's matrix constructor forms (ES 3.00 5.4.2), each read back column by column
vec3 plate(vec2 uv) {
    mat2 a = mat2(uv.x);                                       // a scalar on the diagonal
    mat4 m4 = mat4(uv.x, p_gain, 0.0, 0.0, 0.0, uv.y, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.1, 0.2, 0.3, 1.0);
    mat3 b = mat3(m4);                                         // a larger one's corner
    mat3 m3 = mat3(vec3(uv, 1.0), vec3(p_gain), vec3(0.2));
    mat2x3 c = mat2x3(m3);                                     // another shape's corner
    mat4 e = mat4(mat2(uv.x, 0.2, 0.3, uv.y));                 // a smaller one, identity beyond
    mat3 d = mat3(uv, 0.3, vec3(0.1), 0.4, vec2(p_gain));  // vectors and scalars mixed
    mat2 f = mat2(vec4(uv, uv.yx));
    mat3x2 g = mat3x2(uv, vec2(0.1), uv.yx);
    mat2 h = mat2(true, 2, uv.x, 1u);                          // converted components
    float r = a[0].x + b[1].y * 0.5 + b[0].y * 0.2 + e[3].w * 0.1;
    float gr = c[1].y + c[0].z * 0.5 + d[0].z + d[2].y * 0.3 + f[1].x * 0.2;
    float bl = g[2].y * 0.5 + h[0].x * 0.1 + h[1].y * 0.2 + d[2].z * 0.3 + e[1].y * 0.2;
    return vec3(r * 0.5, gr * 0.4, bl * 0.5);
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
