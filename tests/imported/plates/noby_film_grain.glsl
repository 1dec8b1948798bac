#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
/*{
  "FORMA": 1,
  "PLATE": 970,
  "TITLE": "Improved film grain",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "noby",
  "SOURCE": "https://www.shadertoy.com/view/3sGSWV",
  "LICENCE": "MIT (as the source says)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 1,
    "SEED": 970,
    "TIMES": [0, 1.5]
  },
  "THRESHOLDS": {
    "px>16": {
      "VALUE": 0.1,
      "WHY": "The grain is a hash of pixel coordinates (fract of products, no sine): where a product lands next to a whole number, the Blink kernel (g++) and the WGSL port round it otherwise than llvmpipe's GL compiler, and that pixel takes another value. Measured 0.054-0.072 % of pixels over 16 levels at both tuples, single pixels scattered over the grain; the mean stays at 0.015-0.018."
    }
  },
  "STRESS": {
    "THRESHOLDS": {
      "mean": {
        "VALUE": 2.0,
        "WHY": "The grain is a hash of the pixel and the frame (iFrame, 60 a second of u_t): against float64 more of its products round otherwise as the frame grows, so more single pixels take another grain value — measured worst mean 1.84 levels at u_t = 52.8 (frame 3170) over forma stress --n 10, 0.075 at the still frame, every float32 path alike."
      },
      "ch>1": {
        "VALUE": 11,
        "WHY": "The same scattered grain pixels (worst 10.1 %)."
      },
      "px>16": {
        "VALUE": 12,
        "WHY": "The same scattered grain pixels (worst 10.6 %)."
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
// Shadertoy's iChannel0, an image, read bilinear and repeating, Shadertoy's default
uniform sampler2D iChannel0;  // {"LABEL": "Shadertoy's iChannel0", "WRAP": "repeat"}

// The shader as imported from Shadertoy (forma import shadertoy ichannel_noby_film_grain.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
// Licensed under the MIT license:
// https://opensource.org/licenses/MIT.

// From Dave Hoskins: https://www.shadertoy.com/view/4djSRW
float hash(vec3 p3) {
    p3 = fract(p3 * 0.1031);
    p3 += dot(p3, p3.yzx + 19.19);
    return fract((p3.x + p3.y) * p3.z);
}

// From iq: https://www.shadertoy.com/view/4sfGzS
float noise(vec3 x) {
    vec3 i = floor(x);
    vec3 f = fract(x);
    f = f * f * (3.0 - 2.0 * f);
    return mix(mix(mix(hash(i + vec3(0, 0, 0)), hash(i + vec3(1, 0, 0)), f.x), mix(hash(i + vec3(0, 1, 0)), hash(i + vec3(1, 1, 0)), f.x), f.y), mix(mix(hash(i + vec3(0, 0, 1)), hash(i + vec3(1, 0, 1)), f.x), mix(hash(i + vec3(0, 1, 1)), hash(i + vec3(1, 1, 1)), f.x), f.y), f.z);
}

// Slightly high-passed continuous value-noise.
float grain_source(vec3 x, float strength, float pitch) {
    float center = noise(x);
    float v1 = center - noise(vec3(1, 0, 0) / pitch + x) + 0.5;
    float v2 = center - noise(vec3(0, 1, 0) / pitch + x) + 0.5;
    float v3 = center - noise(vec3(-1, 0, 0) / pitch + x) + 0.5;
    float v4 = center - noise(vec3(0, -1, 0) / pitch + x) + 0.5;

    float total = (v1 + v2 + v3 + v4) / 4.0;
    return mix(1.0, 0.5 + total, strength);
}

// forma import: iResolution is vec3(u_res, 1.0): the canvas in pixels; iFrame counts 60 a second of u_t
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / u_res;

    vec2 x = fragCoord;
    // Alternatively use iTime here instead and change the grain_rate
    // parameter to correspond to frames-per-second.
    float t = mix(0.0, float(int(floor(u_t * 60.0))), step(0.5, uv.x));
    vec3 color = mix(texture(iChannel0, uv * 2.0).rgb, vec3(0.5), step(0.5, uv.y));
    vec3 grain = vec3(0);

    const float grain_strength = 1.0;
    const float grain_rate = 1.0;
    // Range: [0.5, 1.0].
    const float grain_pitch = 1.0;
    float rg = grain_source(vec3(x, floor(grain_rate * (t))), grain_strength, grain_pitch);
    float gg = grain_source(vec3(x, floor(grain_rate * (t + 9.0))), grain_strength, grain_pitch);
    float bg = grain_source(vec3(x, floor(grain_rate * (t - 9.0))), grain_strength, grain_pitch);

    // Consider using values outside the [0, 1] range as well
    // to introduce interesting color shifts to the source.
    const float color_level = 1.0;
    vec3 color_grain = vec3(rg, gg, bg);
    color_grain = mix(vec3(dot(color_grain, vec3(0.2126, 0.7152, 0.0722))), color_grain, color_level);
    grain = color_grain;

    // Control whether to add or multiply or lift the source with the grain.
    // Multiply (0.0) should be more true to life, but adjust to taste.
    const float grain_lift_ratio = 0.5;
    color = max(mix(color * grain, color + (grain - 1.0), grain_lift_ratio), 0.0);

    // After this you would normally perform tone mapping,
    // apply the grain before that.
    fragColor.rgb = color;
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
