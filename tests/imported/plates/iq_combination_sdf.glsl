#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 966,
  "TITLE": "Combination SDF",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "Inigo Quilez",
  "SOURCE": "https://www.shadertoy.com/view/lt3BW2",
  "LICENCE": "MIT (The MIT License, Copyright © 2018 Inigo Quilez, kept in the source)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 1,
    "SEED": 966,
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

// The shader as imported from Shadertoy (forma import shadertoy iq_combination_sdf.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
// The MIT License
// Copyright © 2018 Inigo Quilez
// Permission is hereby granted, free of charge, to any person obtaining a copy of this software and associated documentation files (the "Software"), to deal in the Software without restriction, including without limitation the rights to use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the Software is furnished to do so, subject to the following conditions: The above copyright notice and this permission notice shall be included in all copies or substantial portions of the Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.

// Smooth vs sharp boolean operations for combining shapes

// Related techniques:
//
// Elongation  : https://www.shadertoy.com/view/Ml3fWj
// Rounding    : https://www.shadertoy.com/view/Mt3BDj
// Onion       : https://www.shadertoy.com/view/MlcBDj
// Metric      : https://www.shadertoy.com/view/ltcfDj
// Combination : https://www.shadertoy.com/view/lt3BW2
// Repetition  : https://www.shadertoy.com/view/3syGzz
// Extrusion2D : https://www.shadertoy.com/view/4lyfzw
// Revolution2D: https://www.shadertoy.com/view/4lyfzw
//
// More information here: https://iquilezles.org/articles/distfunctions

float opUnion(float d1, float d2) {
    return min(d1, d2);
}

float opSubtraction(float d1, float d2) {
    return max(-d1, d2);
}

float opIntersection(float d1, float d2) {
    return max(d1, d2);
}

float opSmoothUnion(float d1, float d2, float k) {
    float h = max(k - abs(d1 - d2), 0.0);
    return min(d1, d2) - h * h * 0.25 / k;
}

float opSmoothSubtraction(float d1, float d2, float k) {
    return -opSmoothUnion(d1, -d2, k);
    //float h = max(k-abs(-d1-d2),0.0);
    //return max(-d1, d2) + h*h*0.25/k;
}

float opSmoothIntersection(float d1, float d2, float k) {
    return -opSmoothUnion(-d1, -d2, k);
    //float h = max(k-abs(d1-d2),0.0);
    //return max(d1, d2) + h*h*0.25/k;
}

//-------------------------------------------------

float sdSphere(in vec3 p, in float r) {
    return length(p) - r;
}

float sdRoundBox(vec3 p, vec3 b, float r) {
    vec3 d = abs(p) - b;
    return min(max(d.x, max(d.y, d.z)), 0.0) + length(max(d, 0.0)) - r;
}

//---------------------------------
// forma import: iTime is u_t, the plate's seconds

float map(in vec3 pos) {
    float d = 1e10;

    float an = sin(u_t);

    // opUnion
    {
        vec3 q = pos - vec3(-2.0, 0.0, -1.3);
        float d1 = sdSphere(q - vec3(0.0, 0.5 + 0.3 * an, 0.0), 0.55);
        float d2 = sdRoundBox(q, vec3(0.6, 0.2, 0.7), 0.1);
        float dt = opUnion(d1, d2);
        d = min(d, dt);
    }

    // opSmoothUnion
    {
        vec3 q = pos - vec3(-2.0, 0.0, 1.0);
        float d1 = sdSphere(q - vec3(0.0, 0.5 + 0.3 * an, 0.0), 0.55);
        float d2 = sdRoundBox(q, vec3(0.6, 0.2, 0.7), 0.1);
        float dt = opSmoothUnion(d1, d2, 0.25);
        d = min(d, dt);
    }

    // opSubtraction
    {
        vec3 q = pos - vec3(0.0, 0.0, -1.3);
        float d1 = sdSphere(q - vec3(0.0, 0.5 + 0.3 * an, 0.0), 0.55);
        float d2 = sdRoundBox(q, vec3(0.6, 0.2, 0.7), 0.1);
        float dt = opSubtraction(d1, d2);
        d = min(d, dt);
    }

    // opSmoothSubtraction
    {
        vec3 q = pos - vec3(0.0, 0.0, 1.0);
        float d1 = sdSphere(q - vec3(0.0, 0.5 + 0.3 * an, 0.0), 0.55);
        float d2 = sdRoundBox(q, vec3(0.6, 0.2, 0.7), 0.1);
        float dt = opSmoothSubtraction(d1, d2, 0.25);
        d = min(d, dt);
    }

    // opIntersection
    {
        vec3 q = pos - vec3(2.0, 0.0, -1.3);
        float d1 = sdSphere(q - vec3(0.0, 0.5 + 0.3 * an, 0.0), 0.55);
        float d2 = sdRoundBox(q, vec3(0.6, 0.2, 0.7), 0.1);
        float dt = opIntersection(d1, d2);
        d = min(d, dt);
    }

    // opSmoothIntersection
    {
        vec3 q = pos - vec3(2.0, 0.0, 1.0);
        float d1 = sdSphere(q - vec3(0.0, 0.5 + 0.3 * an, 0.0), 0.55);
        float d2 = sdRoundBox(q - vec3(0.0, 0.5, 0.0), vec3(0.6, 0.2, 0.7), 0.1);
        float dt = opSmoothIntersection(d1, d2, 0.25);
        d = min(d, dt);
    }

    return d;
}

// https://iquilezles.org/articles/normalsSDF
vec3 calcNormal(in vec3 pos) {
    const float ep = 0.0001;
    vec2 e = vec2(1.0, -1.0) * 0.5773;
    return normalize(e.xyy * map(pos + e.xyy * ep) + e.yyx * map(pos + e.yyx * ep) + e.yxy * map(pos + e.yxy * ep) + e.xxx * map(pos + e.xxx * ep));
}

// https://iquilezles.org/articles/rmshadows
float calcSoftshadow(in vec3 ro, in vec3 rd, float tmin, float tmax, const float k) {
    float res = 1.0;
    float t = tmin;
    for (int i = 0; i < 50; i++) {
        float h = map(ro + rd * t);
        res = min(res, k * h / t);
        t += clamp(h, 0.02, 0.20);
        if (res < 0.005 || t > tmax) break;
    }
    return clamp(res, 0.0, 1.0);
}

const int AA = 2;

// forma import: iResolution is vec3(u_res, 1.0): the canvas in pixels
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec3 tot = vec3(0.0);
    for (int m = 0; m < AA; m++)
        for (int n = 0; n < AA; n++) {
            // pixel coordinates
            vec2 o = vec2(float(m), float(n)) / float(AA) - 0.5;
            vec2 p = (-u_res + 2.0 * (fragCoord + o)) / u_res.y;

            vec3 ro = vec3(0.0, 4.0, 8.0);
            vec3 rd = normalize(vec3(p - vec2(0.0, 1.8), -3.5));

            float t = 7.0;
            for (int i = 0; i < 64; i++) {
                vec3 p = ro + t * rd;
                float h = map(p);
                if (abs(h) < 0.001 || t > 11.0) break;
                t += h;
            }

            vec3 col = vec3(0.0);

            if (t < 11.0) {
                vec3 pos = ro + t * rd;
                vec3 nor = calcNormal(pos);
                vec3 lig = normalize(vec3(1.0, 0.8, -0.2));
                float dif = clamp(dot(nor, lig), 0.0, 1.0);
                float sha = calcSoftshadow(pos, lig, 0.001, 1.0, 16.0);
                float amb = 0.5 + 0.5 * nor.y;
                col = vec3(0.05, 0.1, 0.15) * amb + vec3(1.00, 0.9, 0.80) * dif * sha;
            }

            col = sqrt(col);
            tot += col;
        }
    tot /= float(AA * AA);

    fragColor = vec4(tot, 1.0);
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
