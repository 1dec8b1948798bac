#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 962,
  "TITLE": "min, max and clamp of int and uint vectors",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "clamp, min and max of ivecN and uvecN, with scalar and vector bounds, uint values past 2^31 compared unsigned"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 962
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

uniform float p_gain;  // {"LABEL": "scale of the integer grid", "DEFAULT": 10, "MIN": 4, "MAX": 20}

vec3 plate(vec2 uv) {
    ivec3 iv = ivec3(ivec2(uv * p_gain), 3) - 5;
    uvec3 u = uvec3(ivec3(ivec2(uv * p_gain), 3)) * 0x40000001u;   // past 2^31 on the right
    ivec3 a = clamp(iv, -2, 3) + min(iv, ivec3(1)) + max(iv, -1);
    ivec3 b = clamp(iv, ivec3(-3, -1, 0), ivec3(2, 4, 1)) + max(iv.zyx, iv);
    uvec3 c = clamp(u, 0x20000000u, 0xC0000000u);
    uvec3 d = min(u, uvec3(0x90000000u)) ^ max(u, 0x30000000u);
    int e = clamp(iv.x, -1, 1) + min(iv.y, 0) + max(iv.z, 2);
    uint f = max(u.x, 7u);
    vec3 lo = vec3(a + b) * 0.04 + 0.4;
    vec3 hi = vec3(c >> 24u) / 255.0 * 0.5 + vec3(d >> 24u) / 255.0 * 0.5;
    return vec3(lo.x + hi.y * 0.3, lo.y + float(e) * 0.05 + hi.z * 0.3, lo.z + hi.x * 0.3 + float(f >> 30u) * 0.1);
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
