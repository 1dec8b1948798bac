#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 962,
  "TITLE": "Integer Hash - I",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "Inigo Quilez",
  "SOURCE": "https://www.shadertoy.com/view/llGSzw",
  "LICENCE": "MIT (The MIT License, Copyright © 2017 Inigo Quilez, kept in the source)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 1,
    "SEED": 962,
    "TIMES": [0, 1.5]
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

// The shader as imported from Shadertoy (forma import shadertoy iq_integer_hash_1.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
// The MIT License
// Copyright © 2017 Inigo Quilez
// Permission is hereby granted, free of charge, to any person obtaining a copy of this software and associated documentation files (the "Software"), to deal in the Software without restriction, including without limitation the rights to use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the Software is furnished to do so, subject to the following conditions: The above copyright notice and this permission notice shall be included in all copies or substantial portions of the Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.

// See these too:
//
// - https://www.shadertoy.com/view/llGSzw
// - https://www.shadertoy.com/view/XlXcW4
// - https://www.shadertoy.com/view/4tXyWN
//
// Do NOT use this hash as a random number generator. Use it only to inialize
// the seed of a random number generator. Do NOT call this hash recursivelly,
// it is NOT a random number generator.

// Enable this for color noise
float hash1(uint n) {
    // integer hash copied from Hugo Elias
    n = (n << 13U) ^ n;
    n = n * (n * n * 15731U + 789221U) + 1376312589U;
    return float(n & uint(0x7fffffffU)) / float(0x7fffffff);
}

vec3 hash3(uint n) {
    // integer hash copied from Hugo Elias
    n = (n << 13U) ^ n;
    n = n * (n * n * 15731U + 789221U) + 1376312589U;
    uvec3 k = n * uvec3(n, n * 16807U, n * 48271U);
    return vec3(k & uvec3(0x7fffffffU)) / float(0x7fffffff);
}

// forma import: iFrame counts 60 a second of u_t
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    uvec2 p = uvec2(fragCoord);
    vec3 c = hash3(p.x + 1920U * p.y + (1920U * 1080U) * uint(int(floor(u_t * 60.0))));
    fragColor = vec4(c, 1.0);
}

// Shadertoy's entry point, called as Shadertoy calls it: fragCoord in pixels from the
// bottom-left, at the pixel centre (the plate's uv runs y-down). uv is a pixel centre on
// every path, so floor() + 0.5 gives Shadertoy's gl_FragCoord to the bit, where uv times
// u_res alone can round a hash's input to a neighbouring float.
vec3 plate(vec2 uv){
    vec2 fragCoord = floor(vec2(uv.x, 1.0 - uv.y) * u_res) + 0.5;
    vec4 colour = vec4(0.0, 0.0, 0.0, 1.0);
    mainImage(colour, fragCoord);
    return colour.rgb;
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
