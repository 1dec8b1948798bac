#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
/*{
  "FORMA": 1,
  "PLATE": 969,
  "TITLE": "Color temperature (sRGB)",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "Benjamin 'BeRo' Rosseaux",
  "SOURCE": "https://www.shadertoy.com/view/4sc3D7",
  "LICENCE": "CC0 (as the source says)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 969,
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

// The plate's params (forma import): each is one of the host's inputs.
// Shadertoy's iMouse.x; 0 is where Shadertoy starts
uniform float p_mouse_x;  // {"LABEL": "iMouse.x: the pointer, pixels from the left", "DEFAULT": 0, "MIN": 0, "MAX": 4096}
// Shadertoy's iMouse.y; 0 is where Shadertoy starts
uniform float p_mouse_y;  // {"LABEL": "iMouse.y: the pointer, pixels from the bottom", "DEFAULT": 0, "MIN": 0, "MAX": 4096}

// The shader as imported from Shadertoy (forma import shadertoy ichannel_bero_color_temperature.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
// Color temperature (sRGB) stuff
// Copyright (C) 2014 by Benjamin 'BeRo' Rosseaux
// Because the german law knows no public domain in the usual sense,
// this code is licensed under the CC0 license
// http://creativecommons.org/publicdomain/zero/1.0/
const float LuminancePreservationFactor = 1.0;

const float PI2 = 6.2831853071;

// Valid from 1000 to 40000 K (and additionally 0 for pure full white)
vec3 colorTemperatureToRGB(const in float temperature) {
    // Values from: http://blenderartists.org/forum/showthread.php?270332-OSL-Goodness&p=2268693&viewfull=1#post2268693
    mat3 m = (temperature <= 6500.0) ? mat3(vec3(0.0, -2902.1955373783176, -8257.7997278925690), vec3(0.0, 1669.5803561666639, 2575.2827530017594), vec3(1.0, 1.3302673723350029, 1.8993753891711275)) : mat3(vec3(1745.0425298314172, 1216.6168361476490, -8257.7997278925690), vec3(-2666.3474220535695, -2173.1012343082230, 2575.2827530017594), vec3(0.55995389139931482, 0.70381203140554553, 1.8993753891711275));
    return mix(clamp(vec3(m[0] / (vec3(clamp(temperature, 1000.0, 40000.0)) + m[1]) + m[2]), vec3(0.0), vec3(1.0)), vec3(1.0), smoothstep(1000.0, 0.0, temperature));
}

// forma import: iResolution is vec3(u_res, 1.0): the canvas in pixels; iMouse is the params p_mouse_x, p_mouse_y, the button up
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 uv = fragCoord.xy / u_res;
    float temperature = (0.0 > 0.0) ? mix(1000.0, 40000.0, p_mouse_x / u_res.x) : 6550.0; // mix(1000.0, 15000.0, (sin(iTime * (PI2 / 10.0)) * 0.5) + 0.5);
    float temperatureStrength = (0.0 > 0.0) ? (1.0 - clamp((p_mouse_y / u_res.y) * (1.0 / 0.9), 0.0, 1.0)) : 1.0;
    if (uv.y > 0.1) {
        vec3 inColor = texture(iChannel0, uv).xyz;
        vec3 outColor = mix(inColor, inColor * colorTemperatureToRGB(temperature), temperatureStrength);
        outColor *= mix(1.0, dot(inColor, vec3(0.2126, 0.7152, 0.0722)) / max(dot(outColor, vec3(0.2126, 0.7152, 0.0722)), 1e-5), LuminancePreservationFactor);
        fragColor = vec4(outColor, 1.0);
    } else {
        vec2 f = vec2(1.5) / u_res;
        fragColor = vec4(mix(colorTemperatureToRGB(mix(1000.0, 40000.0, uv.x)), vec3(0.0), min(min(smoothstep(uv.x - f.x, uv.x, (temperature - 1000.0) / 39000.0), smoothstep(uv.x + f.x, uv.x, (temperature - 1000.0) / 39000.0)), 1.0 - min(smoothstep(0.04 - f.y, 0.04, uv.y), smoothstep(0.06 + f.y, 0.06, uv.y)))), 1.0);
    }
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
