#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 1109,
  "TITLE": "A lattice hash of atan and acos",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "iq's hash of a lattice cell, the cell an atan/acos sphere uv scaled 320 times (Bandlimited fbm's texCoords): llvmpipe's atan and acos are hundreds to thousands of ulps from correctly rounded, g++'s in the Blink kernel within one, and a cell's edge lies where the two differ"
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

// hash() and the sphere uv of texCoords() in Inigo Quilez's "Bandlimited fbm"
// (https://www.shadertoy.com/view/3tScWd), reduced from a public sweep's failing row;
// The MIT License, Copyright (c) 2020 Inigo Quilez
float hash(vec2 p){
    p = 50.0 * fract(p * 0.3183099 + vec2(0.71, 0.113));
    return -1.0 + 2.0 * fract(p.x * p.y * (p.x + p.y));
}

vec3 plate(vec2 uv){
    vec2 p = (2.0 * uv - 1.0) * vec2(1.25, -1.0);
    vec3 q = normalize(vec3(p, 1.0));
    vec2 cell = 40.0 * vec2(atan(q.x, q.z), acos(q.y));
    return vec3(0.5 + 0.5 * hash(floor(cell * 8.0)));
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
