#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 963,
  "TITLE": "Julia - Distance 1",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "Inigo Quilez",
  "SOURCE": "https://www.shadertoy.com/view/Mss3R8",
  "LICENCE": "MIT (The MIT License, Copyright © 2013 Inigo Quilez, kept in the source)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 1,
    "SEED": 963,
    "TIMES": [0, 1.5]
  },
  "STRESS": {
    "THRESHOLDS": {
      "nonfinite": {
        "VALUE": 3,
        "WHY": "The float64 reference's own: at 159x128 the Blink kernel compiled in double gives 3 non-finite pixels where the orbit's derivative and distance both overflow, while every float32 path is finite there (forma stress still fails a path whose own render holds a NaN); measured 3 at the still frame, 0 at every jittered time."
      },
      "mean": {
        "VALUE": 0.3,
        "WHY": "The orbit of z -> z^2 + c near the Julia set's boundary is chaotic: float64 takes other escape counts and distances at the boundary's pixels, every float32 path alike (worst mean 0.26 levels, ch>1 8.8 %, px>16 0.005 % over forma stress --n 10, at the jittered times; the float32 paths agree with each other at the default thresholds in forma check)."
      },
      "ch>1": {
        "VALUE": 10,
        "WHY": "The same boundary pixels, a level or two each."
      }
    }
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

// The shader as imported from Shadertoy (forma import shadertoy iq_julia_distance_1.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
// The MIT License
// Copyright © 2013 Inigo Quilez
// Permission is hereby granted, free of charge, to any person obtaining a copy of this software and associated documentation files (the "Software"), to deal in the Software without restriction, including without limitation the rights to use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the Software is furnished to do so, subject to the following conditions: The above copyright notice and this permission notice shall be included in all copies or substantial portions of the Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.

// Distance to a traditional Julia set for f(z)=z²+c

// More info here:
// https://iquilezles.org/articles/distancefractals

// Related:
//
// Julia - Distance 1 : https://www.shadertoy.com/view/Mss3R8
// Julia - Distance 2 : https://www.shadertoy.com/view/3llyzl
// Julia - Distance 3 : https://www.shadertoy.com/view/4dXGDX

const int AA = 2;

// forma import: iResolution is vec3(u_res, 1.0): the canvas in pixels
float calc(vec2 p, float time) {
    // non p dependent
    float ltime = 0.5 - 0.5 * cos(time * 0.06);
    float zoom = pow(0.9, 50.0 * ltime);
    vec2 cen = vec2(0.2655, 0.301) + zoom * 0.8 * cos(4.0 + 2.0 * ltime);

    vec2 c = vec2(-0.745, 0.186) - 0.045 * zoom * (1.0 - ltime * 0.5);

    //
    p = (2.0 * p - u_res) / u_res.y;
    vec2 z = cen + (p - cen) * zoom;
    // only derivative length version
    float ld2 = 1.0;
    float lz2 = dot(z, z);
    for (int i = 0; i < 256; i++) {
        ld2 *= 4.0 * lz2;
        z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) + c;
        lz2 = dot(z, z);
        if (lz2 > 200.0) break;
    }
    float d = sqrt(lz2 / ld2) * log(lz2);

    return sqrt(clamp((150.0 / zoom) * d, 0.0, 1.0));
}

// forma import: iTime is u_t, the plate's seconds; iResolution is vec3(u_res, 1.0): the canvas in pixels
void mainImage(out vec4 fragColor, in vec2 fragCoord) {

    float scol = 0.0;
    for (int j = 0; j < AA; j++)
        for (int i = 0; i < AA; i++) {
            vec2 of = -0.5 + vec2(float(i), float(j)) / float(AA);
            scol += calc(fragCoord + of, u_t);
        }
    scol /= float(AA * AA);

    vec3 vcol = pow(vec3(scol), vec3(0.9, 1.1, 1.4));

    vec2 uv = fragCoord / u_res;
    vcol *= 0.7 + 0.3 * pow(16.0 * uv.x * uv.y * (1.0 - uv.x) * (1.0 - uv.y), 0.25);

    fragColor = vec4(vcol, 1.0);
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
