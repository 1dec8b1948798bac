#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 998,
  "TITLE": "Out and inout arguments no C++ reference binds, inside conditions",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "The four Blink refusals of the 10,000 (docs/difftest.md), each in an if's condition, a ?: or a while's test: a file-scope variable passed to inout and to out of a function that reads it, a component of a bool vector passed to out bool, a multi-component swizzle passed to inout and to out. Blink's sequencing pass (lowering/conditional.py) copies each in and back around its call, GLSL's own convention, so the condition becomes statements before the if; before, a later pass found no statement place for the write-back and refused the port by name"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 998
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

float acc = 0.25;
vec3 tint = vec3(0.2, 0.4, 0.6);

// reads the global it is given as well: a C++ reference would alias the two
float bump(inout float a) {
    a += acc * 0.5 + 0.125;
    return a - acc;
}

bool over(out float a, float by) {
    a = acc + by;
    return a > 0.6;
}

bool flip(out bool b, float x) {
    b = x > 0.5;
    return !b;
}

float spin(inout vec2 v) {
    v = vec2(v.y, -v.x) * 0.9;
    return v.x + v.y;
}

bool split(out vec2 w, float x) {
    w = vec2(x, 1.0 - x);
    return w.x > w.y;
}

vec3 plate(vec2 uv) {
    acc = uv.x;
    float r = 0.0;
    if (bump(acc) > 0.3) r += 0.25;
    float s = over(acc, uv.y * 0.5) ? acc : 1.0 - acc;
    bvec3 on = bvec3(uv.x > 0.5, uv.y > 0.5, true);
    if (flip(on.y, uv.x + uv.y * 0.25)) r += 0.125;
    vec3 p = vec3(uv, 0.5);
    if (spin(p.zx) > 0.1 && p.x < 0.8) r += 0.5;
    int n = 0;
    while (n < 3 && split(p.yz, uv.y + float(n) * 0.1)) n++;
    vec3 col = vec3(r + s * 0.5, float(on.y) * 0.5 + p.y * 0.5, p.z + float(n) * 0.2);
    return 0.5 + 0.5 * sin(col * 3.0 + tint);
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
