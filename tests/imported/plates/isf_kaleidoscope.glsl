#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
/*{
  "FORMA": 1,
  "PLATE": 973,
  "TITLE": "Kaleidoscope",
  "ORDER": "IMPORTED / ISF",
  "CREDIT": "VIDVOX",
  "SOURCE": "https://github.com/Vidvox/ISF-Files (ISF/Kaleidoscope.fs, commit 3d3999629d98283f0fc1cd0ea5d6bafb51ef3d1f)",
  "LICENCE": "MIT (the ISF-Files repository's LICENSE, kept beside the originals as LICENSE-ISF-Files)",
  "STANDING": "Imported from ISF by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "ISF shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 973,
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

// The plate's image inputs (forma import), the host's inputs in this order.
// ISF image input 'inputImage'
uniform sampler2D inputImage;  // {"LABEL": "inputImage"}

// The plate's params (forma import): each is one of the host's inputs.
// ISF float 'sides'
uniform float sides;  // {"LABEL": "sides", "DEFAULT": 6.0, "MIN": 1.0, "MAX": 32.0}
// ISF float 'angle'
uniform float angle;  // {"LABEL": "angle", "DEFAULT": 0.0, "MIN": -1.0, "MAX": 1.0}
// ISF float 'slidex'
uniform float slidex;  // {"LABEL": "slidex", "DEFAULT": 0.0, "MIN": 0.0, "MAX": 1.0}
// ISF float 'slidey'
uniform float slidey;  // {"LABEL": "slidey", "DEFAULT": 0.0, "MIN": 0.0, "MAX": 1.0}
// ISF point2D 'center', its x
uniform float center_x;  // {"LABEL": "center x", "DEFAULT": 0.0, "MIN": 0.0, "MAX": 1.0}
// ISF point2D 'center', its y
uniform float center_y;  // {"LABEL": "center y", "DEFAULT": 0.0, "MIN": 0.0, "MAX": 1.0}

// The shader as imported from ISF (forma import isf kaleidoscope.fs); its inputs and ISF's built-ins mapped to the plate's own, as the comment at each declaration says.
const float tau = 6.28318530718;

// forma import: ISF's main() of the pixel; gl_FragColor is isf_FragColor, which it returns
// forma import: RENDERSIZE is u_res, the canvas in pixels; center is the params center_x, center_y
vec4 isf_main(vec2 isf_FragNormCoord, vec4 isf_FragCoord) {
    vec4 isf_FragColor = vec4(0.0);
    // normalize to the center
    vec2 loc = u_res * vec2(isf_FragNormCoord[0], isf_FragNormCoord[1]);
    float r = distance(vec2(center_x, center_y) * u_res, loc);
    float a = atan((loc.y - vec2(center_x, center_y).y * u_res.y), (loc.x - vec2(center_x, center_y).x * u_res.x));

    // kaleidoscope
    a = mod(a, tau / sides);
    a = abs(a - tau / sides / 2.);

    loc.x = r * cos(a + tau * angle);
    loc.y = r * sin(a + tau * angle);

    loc = (vec2(center_x, center_y) * u_res + loc) / u_res;

    loc.x = mod(loc.x + slidex, 1.0);
    loc.y = mod(loc.y + slidey, 1.0);

    // sample the image
    if (loc.x < 0.0) {
        loc.x = mod(abs(loc.x), 1.0);
    }
    if (loc.y < 0.0) {
        loc.y = mod(abs(loc.y), 1.0);
    }
    if (loc.x > 1.0) {
        loc.x = mod(abs(1.0 - loc.x), 1.0);
    }
    if (loc.y > 1.0) {
        loc.y = mod(abs(1.0 - loc.y), 1.0);
    }
    isf_FragColor = texture(inputImage, loc);
    ;
    return isf_FragColor;
}

// ISF's main(), called as an ISF host calls it: isf_FragNormCoord runs 0..1 from the
// bottom-left and gl_FragCoord stands at the pixel's centre (the plate's uv runs
// y-down; uv is a pixel centre on every path, so floor() + 0.5 is the host's to the bit).
vec3 plate(vec2 uv){
    vec2 fc = floor(vec2(uv.x, 1.0 - uv.y) * u_res) + 0.5;
    return isf_main(fc / u_res, vec4(fc, 0.0, 1.0)).rgb;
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
