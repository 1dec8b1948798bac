#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 1107,
  "TITLE": "Round on halves",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "round() of exact halves, of both signs, as a scalar and a vector: GLSL leaves their direction to the implementation, the reference rounds them to even, and Blink's round (C's) away from zero"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5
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

// cells whose centres are exact halves, -8.5 to 7.5: round() meets a tie in every one
vec3 plate(vec2 uv){
    float x = floor(uv.x * 16.0) - 8.0 + 0.5;
    vec2 v = vec2(x, -x) + floor(uv.y * 4.0);
    vec2 r = round(v) / 16.0 + 0.5;
    return vec3(round(x) / 16.0 + 0.5, r);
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
