#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 997,
  "TITLE": "A swizzle written into an element an expression indexes",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "A write to several components of an array element, a matrix column or a struct's array member whose index is an expression, not a name (the generator's long run: `l8[(32 * g1) & 3].xy = ...`), which Blink and WGSL write a component at a time: each index goes into a temporary first, so every component finds one element and the index is evaluated once, before the value, as Mesa evaluates an assignment (an index that steps a counter the value reads shows it). Refused as 'an expression with side effects' before; exact on every target now. A swizzle of a swizzle written to, assigned, stepped or passed out (`l[i].zyx.xy += e`, which a review found: the Blink and WGSL ports did not compile, nor did `v.zyx.xy += e` before), is the one swizzle it names (`.zy`)"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 997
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
uniform float p_a;  // {"LABEL": "a", "DEFAULT": 0.5, "MIN": 0.0, "MAX": 1.0}

struct Bag {
    vec3 arr[3];
    float w;
};

int steps = 0;

float setx(out float x) {
    x = 0.25;
    return 1.0;
}

float setxy(inout vec2 x) {
    x += 0.5;
    return 1.0;
}

int next() {
    steps += 1;
    return steps;
}

vec3 plate(vec2 uv) {
    vec4 l[4] = vec4[4](vec4(uv, 0.1, 0.2), vec4(0.3), vec4(uv.yx, 0.5, 0.6), vec4(0.7));
    int g = int(uv.x * 8.0);
    l[(32 * g) & 3].xy = l[1].yx * 0.5 + uv;
    // the index steps k before the value reads it
    int k = int(uv.y * 4.0);
    l[k++ & 3].zw = vec2(float(k) * 0.125, uv.x);
    l[(g + 1) & 3].wx += vec2(0.25, uv.y);
    l[next() & 3].yz *= vec2(float(steps), 0.5);
    mat3 m = mat3(uv.x);
    m[(g + 2) % 3].zx = uv * 0.75;
    Bag b = Bag(vec3[3](vec3(uv, 0.0), vec3(0.1), vec3(0.2)), p_a);
    b.arr[(g + k) % 3].yz -= uv.yx * b.w;
    // a swizzle of a swizzle written to is the one swizzle it names (.zyx.xy is .zy)
    l[(g * 3) & 3].zyx.xy += uv * 0.4;
    l[1].wzyx.x = uv.y;
    l[2].zyx.z++;
    float s = setx(l[3].wzy.y);
    s += setxy(l[2].xzw.zx);
    vec3 col = vec3(l[0].x + l[1].y, l[2].z + l[3].w, l[(g + 3) & 3].y) + s * 0.1;
    col += m[0] * 0.3 + m[1].zxy * 0.2 + b.arr[0] + b.arr[1] * 0.5 + b.arr[2] * 0.25;
    return fract(col);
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
