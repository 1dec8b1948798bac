#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 968,
  "TITLE": "Compound assignments on uint vectors",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    ">>=, /=, %= of uvecN by a uint and by a uvecN (unsigned, a component at a time), the others on the same bits, ++ and -- of a uvec2, and an ivec shifted by a uint in place"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 968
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

uniform float p_gain;  // {"LABEL": "scale of the integer grid", "DEFAULT": 16, "MIN": 4, "MAX": 32}

// compound assignments on uint vectors: >>=, /= and %= go a component at a time
vec3 plate(vec2 uv) {
    uvec3 u = uvec3(ivec3(ivec2(uv * p_gain), 5)) * 0x9E3779B9u;
    uvec3 a = u; a >>= 3u;
    uvec3 b = u; b /= uvec3(3u, 5u, 7u);
    uvec3 c = u; c %= 11u;
    uvec3 d = u; d >>= uvec3(1u, 2u, 3u);
    uint e = u.x; e >>= 5u; e /= 3u;
    ivec3 f = ivec3(u); f >>= 2u;
    uvec3 g = u; g *= 3u; g <<= 1u; g ^= u; g |= 1u; g &= 0xfffff0ffu;
    uvec2 h = uvec2(7u, 9u); h++; --h; h += 1u;
    float blue = float(f.y & 255) / 512.0 + float(g.z >> 28u) / 32.0 + float(h.x + h.y) * 0.02;
    return vec3(float(a.x >> 24u) / 255.0 + float(b.y % 16u) / 32.0, float(c.z) / 16.0 + float(d.x >> 28u) / 32.0 + float(e >> 28u) / 64.0, blue);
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
