#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 932,
  "TITLE": "Packing",
  "CREDIT": "FORMA test plate",
  "FORMULA": [
    "packUnorm2x16, packSnorm2x16, packHalf2x16 and their unpacks, on values past their ranges"
  ],
  "PALETTE": "NOISE",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 932,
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
// not down to 0: a const 0 lets a compiler fold v * 0.0 to +0 where a uniform's gives
// -0, which a half's sign bit shows (GLSL ES keeps no signed zero to the bit)
uniform float p_a;  // {"LABEL": "the half floats' scale", "DEFAULT": 0.5, "MIN": 0.25, "MAX": 1.0}
vec3 plate(vec2 uv){
    // half floats from -105000 to 105000 at p_a = 1: past the largest half (65504),
    // through its subnormals near 0
    vec2 v = (uv - 0.5) * vec2(3.0, 70000.0) * p_a;
    uint u = packUnorm2x16(uv * 1.2 - 0.1);
    uint s = packSnorm2x16(uv * 2.4 - 1.2);
    uint h = packHalf2x16(v);
    vec2 a = unpackUnorm2x16(u);
    vec2 b = unpackSnorm2x16(s);
    vec2 c = unpackHalf2x16(h);
    return vec3(float(u >> 8u) / 16777215.0, float(h & 65535u) / 65535.0, 0.0)
        + vec3(a.x - b.y, c.x / 3.0, c.y / 70000.0) * 0.1;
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
