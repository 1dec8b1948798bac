#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
/*{
  "FORMA": 1,
  "PLATE": 968,
  "TITLE": "Inverse Barrel Distortion",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "Reinder Nijhoff",
  "SOURCE": "https://www.shadertoy.com/view/Wd3XDr",
  "LICENCE": "MIT (The MIT License, kept in the source)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 1,
    "SEED": 968,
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
// Shadertoy's iChannel0, an image, read bilinear and repeating, Shadertoy's default
uniform sampler2D iChannel0;  // {"LABEL": "Shadertoy's iChannel0", "WRAP": "repeat"}

// The shader as imported from Shadertoy (forma import shadertoy ichannel_reinder_inverse_barrel_distortion.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
// Inverse Barrel Distortion. Created by Reinder Nijhoff 2019
// The MIT License
// @reindernijhoff
//
// https://www.shadertoy.com/view/Wd3XDr
//
// The inverse of a Barrel Distortion.
//
// I couldn't find this function online, so I derived it myself.
// A surprisingly complex formula ;-).
//
// ```
// uv -= .5;
//
// float b = distortion;
// float l = length(uv);
//
// float x0 = pow(9.*b*b*l + sqrt(3.) * sqrt(27.*b*b*b*b*l*l + 4.*b*b*b), 1./3.);
// float x = x0 / (pow(2., 1./3.) * pow(3., 2./3.) * b) - pow(2./3., 1./3.) / x0;
//
// return uv * (x / l) + .5;
// ```
//

const float BARREL_DISTORTION = 1.5;

vec2 barrelDistortion(vec2 uv, float distortion) {
    uv -= .5;
    uv *= 1. + dot(uv, uv) * distortion;
    return uv + .5;
}

vec2 inverseBarrelDistortion(vec2 uv, float distortion) {
    uv -= .5;

    float b = distortion;
    float l = length(uv);

    float x0 = pow(9. * b * b * l + sqrt(3.) * sqrt(27. * b * b * b * b * l * l + 4. * b * b * b), 1. / 3.);
    float x = x0 / (pow(2., 1. / 3.) * pow(3., 2. / 3.) * b) - pow(2. / 3., 1. / 3.) / x0;

    return uv * (x / l) + .5;
}

// forma import: iResolution is vec3(u_res, 1.0): the canvas in pixels; iTime is u_t, the plate's seconds
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord / u_res;

    vec2 uvDist = barrelDistortion(uv, BARREL_DISTORTION);
    vec2 uvInv = inverseBarrelDistortion(uvDist, BARREL_DISTORTION);

    vec3 col = texture(iChannel0, fract(u_t * .5) > .5 ? uvDist : uvInv).rgb;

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
