#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
/*{
  "FORMA": 1,
  "PLATE": 974,
  "TITLE": "Shake",
  "ORDER": "IMPORTED / ISF",
  "CREDIT": "VIDVOX",
  "SOURCE": "https://github.com/Vidvox/ISF-Files (ISF/Shake.fs, commit 3d3999629d98283f0fc1cd0ea5d6bafb51ef3d1f)",
  "LICENCE": "MIT (the ISF-Files repository's LICENSE, kept beside the originals as LICENSE-ISF-Files)",
  "STANDING": "Imported from ISF by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "ISF shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 974,
    "TIMES": [0, 1.5]
  },
  "THRESHOLDS": {
    "mean": {
      "VALUE": 1.0,
      "WHY": "The shake's offsets and turn come from rand(vec2(magnitude, TIME)), fract(sin(dot(...)) * 43758.5453): at a jittered time the Blink kernel's sinf (g++'s libm) and llvmpipe's differ in the last bit that the hash multiplies 43758-fold, so the whole frame shakes to another place by a pixel's fraction. Measured mean 0.80 levels, ch>1 33 %, px>16 0 % at 1 of 4 tuples; TD and WGSL agree to the default."
    },
    "ch>1": {
      "VALUE": 40,
      "WHY": "The same: every pixel of a frame that moved by a fraction of a pixel, by a level or so."
    }
  },
  "STRESS": {
    "THRESHOLDS": {
      "mean": {
        "VALUE": 20,
        "WHY": "Against float64 the same hash is another hash: float64 shakes the frame somewhere else at every jittered time (measured worst mean 17.4 levels, every float32 path alike). What holds this plate is forma check, the float32 paths against each other."
      },
      "ch>1": {
        "VALUE": 100,
        "WHY": "The same: another shake."
      },
      "px>16": {
        "VALUE": 100,
        "WHY": "The same: another shake."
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

// The plate's image inputs (forma import), the host's inputs in this order.
// ISF image input 'inputImage'
uniform sampler2D inputImage;  // {"LABEL": "inputImage"}

// The plate's params (forma import): each is one of the host's inputs.
// ISF float 'magnitude'
uniform float magnitude;  // {"LABEL": "magnitude", "DEFAULT": 0.0, "MIN": 0.0, "MAX": 2.0}
// ISF float 'intensity'
uniform float intensity;  // {"LABEL": "intensity", "DEFAULT": 1.0, "MIN": 0.0, "MAX": 10.0}

// The shader as imported from ISF (forma import isf shake.fs); its inputs and ISF's built-ins mapped to the plate's own, as the comment at each declaration says.
const float pi = 3.14159265359;

float rand(vec2 co) {
    return fract(sin(dot(co.xy, vec2(12.9898, 78.233))) * 43758.5453);
}

// forma import: ISF's main() of the pixel; gl_FragColor is isf_FragColor, which it returns
// forma import: RENDERSIZE is u_res, the canvas in pixels; TIME is u_t, the plate's seconds
vec4 isf_main(vec2 isf_FragNormCoord, vec4 isf_FragCoord) {
    vec4 isf_FragColor = vec4(0.0);
    float offset = 0.1 * magnitude;
    vec2 uv = isf_FragCoord.xy / u_res.xy;
    float rotation = intensity * 2.0 * pi * rand(vec2(magnitude, u_t));
    float yOffset = offset * sin(u_t * 1.0 * cos(u_t * intensity) + rotation) * rand(vec2(magnitude, u_t));
    float xOffset = offset * cos(u_t * 1.0 * cos(u_t * intensity) + rotation) * rand(vec2(1.0 - magnitude, u_t));
    ;

    float zoom = 1.0 + offset;

    uv = (uv - 0.5) / zoom + 0.5;

    uv.y += yOffset;
    uv.x += xOffset;

    isf_FragColor = texture(inputImage, uv);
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
