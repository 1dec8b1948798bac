#version 300 es
precision highp float;
precision highp sampler2D;
/*{
  "FORMA": 1,
  "PLATE": 930,
  "TITLE": "Image warp",
  "CREDIT": "FORMA test plate",
  "FORMULA": [
    "a swirl about the centre, a fetched pixel, and a read past the edge"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 930,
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
uniform sampler2D i_src;    // {"LABEL": "the image to swirl", "DEFAULT": "checker"}
uniform sampler2D i_over;   // {"LABEL": "laid over it by its alpha", "DEFAULT": "alpha-edge"}

uniform float p_swirl;      // {"LABEL": "swirl, radians at the centre", "DEFAULT": 2.5, "MIN": -6, "MAX": 6}
uniform float p_zoom;       // {"LABEL": "zoom out past the edge", "DEFAULT": 1.3, "MIN": 0.5, "MAX": 2}

vec3 plate(vec2 uv){
    // texture coordinates run up from the bottom-left, the plate's uv runs down
    vec2 st = vec2(uv.x, 1.0 - uv.y);
    vec2 c = (st - 0.5) * p_zoom;
    float a = p_swirl * exp(-6.0 * dot(c, c));
    vec2 w = 0.5 + mat2(cos(a), sin(a), -sin(a), cos(a)) * c;
    vec3 col = texture(i_src, w).rgb;
    // one texel fetched exactly, where it stands
    ivec2 size = textureSize(i_src, 0);
    vec3 px = texelFetch(i_src, ivec2(st * vec2(size)), 0).rgb;
    col = mix(col, px, 0.2);
    vec4 over = textureLod(i_over, st, 0.0);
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
