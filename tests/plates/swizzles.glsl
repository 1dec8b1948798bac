#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 903,
  "TITLE": "Swizzles and builtins",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "swizzle reads and writes, out params, builtins Blink lacks, reserved names"
  ],
  "PALETTE": "FRACTALS",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 903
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

uniform float p_mix; // {"LABEL": "blend", "DEFAULT": 0.4, "MIN": 0.0, "MAX": 1.0}

// Writes through out and inout, from swizzled arguments.
void split(vec2 v, out vec2 a, inout vec3 b) {
    a = v.yx * 0.5;
    b.xy += v;
}

// A plate function named like Blink's own lerp.
vec3 lerp(vec3 a, vec3 b, float t) { return mix(a, b, t); }

vec3 plate(vec2 uv) {
    vec3 p = vec3(uv, 0.5);
    p.xz = p.zx * 0.8;
    p.xy += vec2(0.1, -0.05);
    p.yz *= 1.5;
    vec3 q = vec3(0.0);
    split(p.zy, q.xz, p);
    float local = fract(uv.x * 7.3) + mod(-uv.y * 3.1, 0.7);
    float param = step(0.5, uv.y) * 0.2 + smoothstep(0.2, 0.8, uv.x) * 0.3;
    vec2 w = normalize(p.xy + 0.3).yx;
    float new = distance(w, vec2(radians(30.0))) + tanh(uv.x * 4.0 - 2.0) + exp2(-uv.y);
    int k = min(int(uv.x * 10.0), 7) + max(2, int(uv.y * 3.0)) + abs(-3);
    vec3 c = lerp(p, q.zyx, clamp(local, 0.0, 1.0));
    c = clamp(c, 0.0, 1.0) * 0.6 + vec3(param, new * 0.1, float(k) * 0.02) + abs(vec3(uv - 0.5, -0.2)) * 0.2;
    c.rb = max(c.rb, vec2(0.05));
    return mix(c, vec3(fract(new)), p_mix);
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
