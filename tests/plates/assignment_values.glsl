#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 954,
  "TITLE": "Assignments used as values",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a = b = c, an initialiser that assigns, += and -- inside expressions, an assignment on the right of || and && and on one side of ?:, assignments in loop tests and the comma operator: in GLSL's order, short circuits kept"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 954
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

uniform float p_gain;  // {"LABEL": "gain", "DEFAULT": 0.4, "MIN": 0.0, "MAX": 1.0}

float g = 0.0;

vec3 plate(vec2 uv) {
    float a, b, c = uv.x;
    a = b = c * 0.5;                       // a chain
    float pa, q = pa = uv.y * 0.5;         // an initialiser that assigns
    int i = 0;
    int j = (i += 2) * 3;                  // 6, and i is 2
    int m = --i;                           // 1
    float hits = 0.0;
    // the right of || runs only where the left is false, the right of && where it is true
    if (uv.x > 0.5 || (hits += 0.25) > 1.0) hits += 0.5;
    if (uv.y > 0.5 && (g = uv.x) > 0.25) hits += 0.125;
    float t = uv.y > 0.7 ? (q += 0.2) : (pa -= 0.1);
    int n = 0;
    float w = 0.0;
    while ((n += 1) < 4) w += 0.05;        // the test's step before every test
    for (int s = 0; s++ < 3;) w += 0.02;
    float e = (g += 0.1, g * p_gain);      // the comma: left, then right
    float blue = w + e + g * 0.2;
    return vec3(a + b * 0.2 + float(j - m) * 0.02, q + pa * 0.5 + t * 0.2 + hits * 0.3, blue);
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
