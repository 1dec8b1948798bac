#version 300 es
precision highp float;
precision highp sampler2D;
/*{
  "FORMA": 1,
  "PLATE": 915,
  "TITLE": "Sampler parameters",
  "CREDIT": "FORMA test plate",
  "FORMULA": [
    "a helper taking a sampler2D, called with two images and through another helper:",
    "each port specialises it per image (bicubic_i_src, bicubic_i_over)"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 915,
    "ENDS": true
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

// The plate's image inputs: the host's inputs in this order (TD: sTD2DInputs[i]).
uniform sampler2D i_src;    // {"LABEL": "the image to blur", "DEFAULT": "checker"}
uniform sampler2D i_over;   // {"LABEL": "laid over it by its alpha", "DEFAULT": "alpha-edge"}

uniform float p_spread;     // {"LABEL": "spread of the taps, in texels", "DEFAULT": 1.5, "MIN": 0, "MAX": 4}

// four taps about p, a texel apart times the spread: the image t is a parameter
vec4 taps(sampler2D t, vec2 p){
    vec2 d = p_spread / vec2(textureSize(t, 0));
    return 0.25 * (texture(t, p + vec2(d.x, 0.0)) + texture(t, p - vec2(d.x, 0.0))
                 + texture(t, p + vec2(0.0, d.y)) + texture(t, p - vec2(0.0, d.y)));
}

// the blur mixed with one texel fetched where it stands (a nested sampler call)
vec4 soft(sampler2D img, vec2 p, float k){
    ivec2 size = textureSize(img, 0);
    vec4 px = texelFetch(img, ivec2(p * vec2(size)), 0);
    return mix(taps(img, p), px, k);
}

vec3 plate(vec2 uv){
    // texture coordinates run up from the bottom-left, the plate's uv runs down
    vec2 st = vec2(uv.x, 1.0 - uv.y);
    vec3 col = soft(i_src, st, 0.2).rgb;
    vec4 over = taps(i_over, st);
    return mix(col, over.rgb, over.a * 0.7);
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
