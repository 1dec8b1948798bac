#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 950,
  "TITLE": "?: with side effects",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a ?: whose condition calls a function writing the global a side reads, a side that calls one, a side counting with ++, a side writing through modf: the condition first, then one side"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 3,
    "SEED": 950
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
float tick(float by) { g += by; return g; }
int n = 0;
int count() { n += 1; return n; }

vec3 plate(vec2 uv) {
    g = uv.x;
    // tick() runs before the side reads g (select() would read g first)
    float a = tick(0.3) > 0.6 ? g : 1.0 - g;
    // tick() runs only where the left side is not taken
    float b = uv.y > 0.5 ? uv.y : tick(p_gain);
    // one side counts, the other steps n after reading it
    float c = uv.x < 0.5 ? float(count()) : float(n++) * 0.5;
    // modf writes f only where its side is taken
    float f = 0.25;
    float d = uv.y < 0.3 ? modf(uv.x * 4.0, f) : 0.5;
    return vec3(a * 0.7, b * 0.5 + d * 0.3, c * 0.2 + f * 0.1 + g * 0.1);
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
