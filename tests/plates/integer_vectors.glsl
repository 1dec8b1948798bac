#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 961,
  "TITLE": "Integer and boolean operators C++ spells otherwise",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "^^ of bools, ~ of int and uint vectors, sign and abs of ints and int vectors, shifts of uvec by uvec, uvec by ivec and ivec by uint (still arithmetic), % of an ivec, bitwise uvec operators, comparisons, not, and bit casts of vectors"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 961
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

vec3 plate(vec2 uv) {
    ivec3 iv = ivec3(ivec2(uv * p_gain), 5) - 8;
    uvec3 u = uvec3(ivec3(ivec2(uv * p_gain), 5)) * 0x9E3779B9u;
    bool a = uv.x > 0.5, b = uv.y > 0.5;
    float x = (a ^^ b) ? 0.3 : 0.0;                  // C++ has no ^^
    ivec3 n = ~iv;                                    // ~ of an int vector
    uvec3 un = ~u;
    int s = sign(iv.x);                               // sign of an int, of an int vector
    ivec3 sv = sign(iv);
    ivec3 av = abs(iv);                               // abs of an int vector
    uvec3 s1 = u >> uvec3(3u, 5u, 7u);                // uvec by uvec, ivec by uint, ...
    uvec3 s2 = u << ivec3(1, 2, 3);
    ivec3 s3 = iv >> 1u;                              // still arithmetic: the int's own
    int s4 = iv.y >> uint(2);
    ivec3 s5 = iv << ivec3(1, 2, 3);
    ivec3 m = (iv + 8) % 3;                           // % of an ivec
    uvec3 bw = (u & uvec3(0xff00ff00u)) | (u ^ 0x0f0f0f0fu);
    bvec3 lt = lessThan(iv, ivec3(0));
    bvec3 ge = greaterThanEqual(u, uvec3(0x80000000u));
    bool eq = all(equal(iv, iv)) && any(notEqual(u, uvec3(0u)));
    bvec3 nt = not(lt);
    ivec3 fb = floatBitsToInt(vec3(uv, 1.5));
    uvec2 fu = floatBitsToUint(uv);
    vec2 back = intBitsToFloat(fb.xy) - uintBitsToFloat(fu);
    float r = x + float(n.x + s + sv.y + av.z) * 0.02 + float(un.y >> 29u) * 0.03;
    float g = float(s1.x >> 24u) / 512.0 + float(s2.y >> 28u) / 32.0;
    g += float(s3.x + s4 + s5.z) * 0.01 + float(m.y) * 0.05;
    float bl = float(bw.z >> 28u) / 32.0 + (lt.x ? 0.1 : 0.0) + (ge.y ? 0.1 : 0.0);
    bl += (nt.z ? 0.1 : 0.0) + (eq ? 0.1 : 0.0) + back.x + back.y;
    return vec3(r, g, bl);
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
