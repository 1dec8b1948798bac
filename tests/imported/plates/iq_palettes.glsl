#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 960,
  "TITLE": "Palettes",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "Inigo Quilez",
  "SOURCE": "https://www.shadertoy.com/view/ll2GD3",
  "LICENCE": "MIT (The MIT License, Copyright © 2015 Inigo Quilez, kept in the source)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 1,
    "SEED": 960,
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

// The shader as imported from Shadertoy (forma import shadertoy iq_palettes.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
// The MIT License
// https://www.youtube.com/c/InigoQuilez
// https://iquilezles.org/
// Copyright © 2015 Inigo Quilez
// Permission is hereby granted, free of charge, to any person obtaining a copy of this software and associated documentation files (the "Software"), to deal in the Software without restriction, including without limitation the rights to use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the Software is furnished to do so, subject to the following conditions: The above copyright notice and this permission notice shall be included in all copies or substantial portions of the Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.

// A simple way to create color variation in a cheap way (yes, trigonometrics ARE cheap
// in the GPU, don't try to be smart and use a triangle wave instead).

// See https://iquilezles.org/articles/palettes for more information

vec3 pal(in float t, in vec3 a, in vec3 b, in vec3 c, in vec3 d) {
    return a + b * cos(6.28318 * (c * t + d));
}

// forma import: iResolution is vec3(u_res, 1.0): the canvas in pixels; iTime is u_t, the plate's seconds
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 p = fragCoord.xy / u_res;

    // animate
    p.x += 0.01 * u_t;

    // compute colors
    vec3 col = pal(p.x, vec3(0.5, 0.5, 0.5), vec3(0.5, 0.5, 0.5), vec3(1.0, 1.0, 1.0), vec3(0.0, 0.33, 0.67));
    if (p.y > (1.0 / 7.0)) col = pal(p.x, vec3(0.5, 0.5, 0.5), vec3(0.5, 0.5, 0.5), vec3(1.0, 1.0, 1.0), vec3(0.0, 0.10, 0.20));
    if (p.y > (2.0 / 7.0)) col = pal(p.x, vec3(0.5, 0.5, 0.5), vec3(0.5, 0.5, 0.5), vec3(1.0, 1.0, 1.0), vec3(0.3, 0.20, 0.20));
    if (p.y > (3.0 / 7.0)) col = pal(p.x, vec3(0.5, 0.5, 0.5), vec3(0.5, 0.5, 0.5), vec3(1.0, 1.0, 0.5), vec3(0.8, 0.90, 0.30));
    if (p.y > (4.0 / 7.0)) col = pal(p.x, vec3(0.5, 0.5, 0.5), vec3(0.5, 0.5, 0.5), vec3(1.0, 0.7, 0.4), vec3(0.0, 0.15, 0.20));
    if (p.y > (5.0 / 7.0)) col = pal(p.x, vec3(0.5, 0.5, 0.5), vec3(0.5, 0.5, 0.5), vec3(2.0, 1.0, 0.0), vec3(0.5, 0.20, 0.25));
    if (p.y > (6.0 / 7.0)) col = pal(p.x, vec3(0.8, 0.5, 0.4), vec3(0.2, 0.4, 0.2), vec3(2.0, 1.0, 1.0), vec3(0.0, 0.25, 0.25));

    // band
    float f = fract(p.y * 7.0);
    // borders
    col *= smoothstep(0.49, 0.47, abs(f - 0.5));
    // shadowing
    col *= 0.5 + 0.5 * sqrt(4.0 * f * (1.0 - f));

    fragColor = vec4(col, 1.0);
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
