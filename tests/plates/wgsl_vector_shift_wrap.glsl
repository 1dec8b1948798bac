#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 984,
  "TITLE": "A constant vector conversion shifted past 32 bits",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "uvec2(ivec2(1, -7) & ivec2(65535)) << uvec2(3, 22): GLSL keeps the low 32 bits, WGSL's constant evaluation refuses a u32 shift that loses a set bit, so the port writes the conversion's value folded (the generator's seed 0, program 514, an invalid port); and the same for an ivec3 of a uvec3; and shifts whose amounts are abs, sign, clamp of constant vectors, which naga also evaluates (program 3534, the port naga refused: it had not folded them), or integer conversions of float constants (program 6341, likewise)"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 984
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

uniform float p_mix;  // {"LABEL": "mix", "DEFAULT": 0.5, "MIN": 0.0, "MAX": 1.0}

vec3 plate(vec2 uv) {
    uvec2 a = uvec2(ivec2(1, -7) & ivec2(65535)) << uvec2(3, 22);
    ivec3 b = ivec3(uvec3(0xFFFFu, 3u, 0x80000001u) << uvec3(17, 31, 1));
    uvec2 px = uvec2(uv * 64.0);
    float r = float((a.x * px.x ^ a.y * px.y) >> 24u) / 255.0;
    float g = float(uint(b.x ^ b.y ^ b.z) >> 24u) / 255.0;
    // a shift by builtins of constants, which naga evaluates as well (program 3534)
    uvec2 c = (~uvec2(1u, 0u)) << uvec2(abs(ivec2(-2, 16)) & ivec2(31));
    ivec2 d = ivec2(0x7FFFFFFF) << (clamp(ivec2(3, -4), 0, 2) + sign(ivec2(-9, 9)) + 1);
    g = fract(g + float((c.x ^ c.y ^ uint(d.x ^ d.y)) >> 28u) / 16.0);
    // a shift by integer conversions of float constants, which naga evaluates too (program 6341)
    uvec2 e = uvec2(7u, 0x9E3779B9u) << (ivec2(vec2(-1.5, -1.75) + 0.0625) & ivec2(31));
    uint f = 3u << uint(int(1.5 + 29.75));
    g = fract(g + float((e.x ^ e.y ^ f) >> 28u) / 16.0);
    return mix(vec3(r, g, 0.5), ramp(uv.x), p_mix * 0.5);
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
