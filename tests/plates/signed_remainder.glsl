#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 1110,
  "TITLE": "A tile parity of a negative hash",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "a tile's parity, int(1000 sin(dot(tile, k))) % 2, over tiles on both sides of 0: GLSL ES leaves % of a negative operand undefined (5.9); llvmpipe takes the unsigned remainder of its bits (-9 % 2 is 1), C and the Blink kernel truncate (-1), so half the negative tiles are lit in one and dark in the other"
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

// tiles of a 16 x 13 grid about the centre; each lit where a sine hash of
// its id leaves a remainder under 1 by 2 (a negative one's is -1 or 1, as the host likes)
vec3 plate(vec2 uv){
    vec2 tile = floor((uv - 0.5) * vec2(16.0, 13.0));
    int h = int(1e3 * sin(dot(tile, vec2(12.9898, 78.233))));
    return vec3(h % 2 < 1 ? 1.0 : 0.2);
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
