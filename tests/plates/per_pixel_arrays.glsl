#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 966,
  "TITLE": "File-scope arrays that functions write",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a float array, a vec2 array and a struct array at file scope, written by functions, an element passed to inout of a function that reads the array, a function returning a value whose call writes it, and one written in a loop; each pixel starts from the initialisers"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 966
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

uniform float p_gain;  // {"LABEL": "how much each write adds", "DEFAULT": 0.3, "MIN": 0.0, "MAX": 1.0}

struct Tap { float w; int n; };

// Written by functions: each pixel starts from the initialisers, as GLSL gives every
// invocation its own copy of a global.
float hist[4] = float[4](0.1, 0.2, 0.3, 0.4);
vec2 trail[2] = vec2[2](vec2(0.0), vec2(0.5));
Tap taps[2] = Tap[2](Tap(0.2, 1), Tap(0.6, 2));
float ramp_[3] = float[3](0.3, 0.2, 0.1);

void put(int i, float v) { hist[i] = hist[i] * 0.5 + v; }
// returns a value whose computation writes the array (the write-back comes after)
float push(vec2 p) { trail[1] = trail[0]; trail[0] = p; put(3, p.y * p_gain); return hist[3]; }
void halve(inout float x) { x *= 0.5; hist[0] += 0.05; }
void tap(int k, float by) { taps[k].w += by; taps[k].n++; }
void fill(float by) { for (int i = 0; i < 3; i++) ramp_[i] += float(i) * by; }

vec3 plate(vec2 uv) {
    put(1, uv.x * p_gain);
    put(int(uv.y * 3.99), 0.2);
    float last = push(uv);
    halve(hist[2]);           // an element passed to inout, by a function that reads it
    tap(int(uv.x * 1.99), uv.y);
    fill(uv.x * 0.2);
    float r = hist[1] + hist[2] * 0.5 + ramp_[2] * 0.5 - ramp_[0] * 0.2;
    float g = trail[1].x + trail[0].y * 0.5 + last * 0.2;
    float b = taps[0].w * 0.4 + taps[1].w * 0.3 + float(taps[0].n + taps[1].n) * 0.05 + hist[0] * 0.2;
    return vec3(r, g, b);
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
