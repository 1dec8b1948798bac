#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 935,
  "TITLE": "sine hash strip",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "left of p_edge: hash(p) = fract(sin(dot(p, (12.9898, 78.233)) * p_scale) * 43758.5453)",
    "in three rounds, the shader hash float32 cannot hold still (g++'s sinf and llvmpipe's",
    "differ in the last bit); right of it a smooth ramp of uv a port must render as the page does"
  ],
  "PALETTE": "FRACTALS",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 935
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

uniform float p_scale;  // {"LABEL": "scale of the hash", "DEFAULT": 40.0, "MIN": 10.0, "MAX": 100.0}
uniform float p_edge;   // {"LABEL": "edge of the hashed strip", "DEFAULT": 0.3, "MIN": 0.1, "MAX": 0.4}

float sine_hash(vec2 p) {
    return fract(sin(dot(p, vec2(12.9898, 78.233)) * p_scale) * 43758.5453);
}

vec3 plate(vec2 uv) {
    if (uv.x < p_edge) {
        // three rounds: each multiplies a last-bit difference of sin by 43758.5
        float h = sine_hash(uv);
        h = sine_hash(vec2(h, uv.x));
        return vec3(sine_hash(vec2(uv.y, h)));
    }
    float t = 0.6 * uv.x + 0.3 * uv.y;
    return ramp(t) * (0.75 + 0.25 * uv.y);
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
