#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 967,
  "TITLE": "RayMarching starting point",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "Martijn Steinrucken (The Art of Code / BigWings)",
  "SOURCE": "https://www.shadertoy.com/view/WtGXDD",
  "LICENCE": "MIT (as the source says)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 967,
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

// The plate's params (forma import): each is one of the host's inputs.
// Shadertoy's iMouse.x; 0 is where Shadertoy starts
uniform float p_mouse_x;  // {"LABEL": "iMouse.x: the pointer, pixels from the left", "DEFAULT": 0, "MIN": 0, "MAX": 4096}
// Shadertoy's iMouse.y; 0 is where Shadertoy starts
uniform float p_mouse_y;  // {"LABEL": "iMouse.y: the pointer, pixels from the bottom", "DEFAULT": 0, "MIN": 0, "MAX": 4096}

// The shader as imported from Shadertoy (forma import shadertoy bigwings_raymarching_starting_point.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
// "RayMarching starting point"
// by Martijn Steinrucken aka The Art of Code/BigWings - 2020
// The MIT License
// Permission is hereby granted, free of charge, to any person obtaining a copy of this software and associated documentation files (the "Software"), to deal in the Software without restriction, including without limitation the rights to use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the Software, and to permit persons to whom the Software is furnished to do so, subject to the following conditions: The above copyright notice and this permission notice shall be included in all copies or substantial portions of the Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
// Email: countfrolic@gmail.com
// Twitter: @The_ArtOfCode
// YouTube: youtube.com/TheArtOfCodeIsCool
// Facebook: https://www.facebook.com/groups/theartofcode/
//
// You can use this shader as a template for ray marching shaders

const int MAX_STEPS = 100;
const float MAX_DIST = 100.;
const float SURF_DIST = .001;
const float TAU = 6.283185;
const float PI = 3.141592;

mat2 Rot(float a) {
    float s = sin(a), c = cos(a);
    return mat2(c, -s, s, c);
}

float sdBox(vec3 p, vec3 s) {
    p = abs(p) - s;
    return length(max(p, 0.)) + min(max(p.x, max(p.y, p.z)), 0.);
}

float GetDist(vec3 p) {
    float d = sdBox(p, vec3(1));

    return d;
}

float RayMarch(vec3 ro, vec3 rd) {
    float dO = 0.;

    for (int i = 0; i < MAX_STEPS; i++) {
        vec3 p = ro + rd * dO;
        float dS = GetDist(p);
        dO += dS;
        if (dO > MAX_DIST || abs(dS) < SURF_DIST) break;
    }

    return dO;
}

vec3 GetNormal(vec3 p) {
    vec2 e = vec2(.001, 0);
    vec3 n = GetDist(p) - vec3(GetDist(p - e.xyy), GetDist(p - e.yxy), GetDist(p - e.yyx));

    return normalize(n);
}

vec3 GetRayDir(vec2 uv, vec3 p, vec3 l, float z) {
    vec3 f = normalize(l - p), r = normalize(cross(vec3(0, 1, 0), f)), u = cross(f, r), c = f * z, i = c + uv.x * r + uv.y * u;
    return normalize(i);
}

// forma import: iResolution is vec3(u_res, 1.0): the canvas in pixels; iMouse is the params p_mouse_x, p_mouse_y, the button up
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = (fragCoord - .5 * u_res) / u_res.y;
    vec2 m = vec2(p_mouse_x, p_mouse_y) / u_res;

    vec3 ro = vec3(0, 3, -3);
    ro.yz *= Rot(-m.y * PI + 1.);
    ro.xz *= Rot(-m.x * TAU);

    vec3 rd = GetRayDir(uv, ro, vec3(0, 0., 0), 1.);
    vec3 col = vec3(0);

    float d = RayMarch(ro, rd);

    if (d < MAX_DIST) {
        vec3 p = ro + rd * d;
        vec3 n = GetNormal(p);
        vec3 r = reflect(rd, n);

        float dif = dot(n, normalize(vec3(1, 2, 3))) * .5 + .5;
        col = vec3(dif);
    }

    col = pow(col, vec3(.4545)); // gamma correction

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
