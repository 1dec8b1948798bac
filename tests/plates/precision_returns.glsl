#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 1106,
  "TITLE": "Precision on returns",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "precision qualifiers where GLSL ES allows them: before a function's return type, on its parameters and locals (ISF TV Static's highp float noise(vec2): its Blink port did not compile)"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5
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

// precision qualifiers on a return type, a parameter and a local: C++ (Blink) has none,
// WGSL none, TouchDesigner's GLSL keeps them
highp float noise(highp vec2 co){
    return fract(sin(dot(co, vec2(12.9898, 78.233))) * 43758.5453);
}

mediump vec3 tint(in lowp float k, mediump vec3 c){
    highp vec3 t = c * k;
    return t;
}

vec3 plate(vec2 uv){
    float n = floor(noise(floor(uv * 8.0)) * 4.0) / 4.0;
    return tint(0.5 + 0.5 * n, vec3(uv, 1.0 - uv.x));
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
