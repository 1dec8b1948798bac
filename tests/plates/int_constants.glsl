#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 952,
  "TITLE": "Integer constants at the edges",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "uint(-1), 1 << 31, 2147483647 + 1 in a const, 65536 * 65536, 3u << 31, -2147483648, 0xFFFFFFFF as an int, 0u - 1u: GLSL's 32-bit values, which WGSL's constant evaluation refuses as written"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 952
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

uniform float p_gain;  // {"LABEL": "gain", "DEFAULT": 0.4, "MIN": 0.0, "MAX": 1.0}



vec3 plate(vec2 uv) {
    uint all1 = uint(-1);                 // 0xffffffffu
    int top = 1 << 31;                    // -2147483648
    const int wrapped = 2147483647 + 1;   // -2147483648 again
    int square = 65536 * 65536;           // 0
    uint hi = 3u << 31;                   // 0x80000000u
    int least = -2147483648;
    int bits = 0xFFFFFFFF;                // -1
    uint under = 0u - 1u;                 // 0xffffffffu
    int x = int(uv.x * 255.0);
    float r = float(uint(x) & (all1 >> 24)) / 255.0;
    float g = uv.y * (square == 0 ? 1.0 : 0.2) * ((top == least && wrapped == top) ? 1.0 : 0.3);
    float b = float((hi >> 28) + uint(bits & 3)) / 16.0 + (under == all1 ? 0.2 : 0.0);
    return vec3(r, g, b * p_gain * 2.0);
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
