#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 969,
  "TITLE": "Bit casts, roundEven and isnan of vector expressions",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "floatBitsToInt, intBitsToFloat, roundEven and isnan of a vector expression, not a variable: evaluated once into a variable, then each component cast"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 969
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

uniform float p_gain;  // {"LABEL": "scale", "DEFAULT": 2.0, "MIN": 0.5, "MAX": 4.0}

// scalar helpers of a vector expression: its value is taken once, then read a component at a time
vec3 plate(vec2 uv) {
    ivec2 b = floatBitsToInt(uv * p_gain + 0.5);
    vec2 back = intBitsToFloat(b + ivec2(1, 0));
    vec2 r = roundEven(uv * 7.0);
    bvec2 n = isnan(floor(uv * 0.5) / floor(uv.yx * 0.5));
    return vec3(back.x * 0.3 + r.x * 0.05, float(b.y & 255) / 255.0 + r.y * 0.05, n.x ? 0.7 : 0.2);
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
