#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 1105,
  "TITLE": "Hoskins hash stars",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "Dave Hoskins' hash12 of a lattice cell, stepped at 0.97 into stars: its vec3 dot is summed in another order by llvmpipe than by the Blink emulation, a last bit apart at about one cell in 200, each a star in one render and not the other"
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

// hash12 of "Hash without Sine" (https://www.shadertoy.com/view/4djSRW), Copyright (c)
// 2014 David Hoskins, MIT License, as countless Shadertoy shaders have it: exact at a
// lattice point, so only the order of dot's sum moves it
float hash12(vec2 p){
    vec3 p3 = fract(vec3(p.xyx) * .1031);
    p3 += dot(p3, p3.yzx + 33.33);
    return fract((p3.x + p3.y) * p3.z);
}

vec3 plate(vec2 uv){
    vec2 g = floor(uv * 40.0);
    float h = hash12(g);
    float star = step(0.97, h) * (0.5 + 0.5 * sin(h * 100.0));
    return mix(vec3(0.0, 0.0, 0.1), vec3(0.1, 0.0, 0.2), uv.y) + star;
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
