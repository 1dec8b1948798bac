#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 951,
  "TITLE": "Out arguments indexed once",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "an array element passed to inout and out parameters with an index that calls a function or steps a variable: the index evaluated once, the element copied in and back"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 951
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

int k = 0;
int next() { k++; return k; }
void halve(inout float x) { x *= 0.5; }
void put(out float x, float v) { x = v; }

vec3 plate(vec2 uv) {
    float a[4] = float[4](uv.x, uv.y, 0.8, 0.6);
    halve(a[next()]);              // a[1], k is 1
    int i = 1;
    halve(a[i++]);                 // a[1] again, i is 2
    put(a[i++ + 1], uv.x * p_gain); // a[3], i is 3
    vec3 v[2] = vec3[2](vec3(uv, 0.2), vec3(0.4));
    halve(v[next() - 1].y);        // k is 2: v[1].y
    float blue = v[1].y + float(k) * 0.1 + v[0].x * 0.2;
    return vec3(a[0] * 0.3 + a[1], a[2] * 0.5 + a[3] + float(i) * 0.05, blue);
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
