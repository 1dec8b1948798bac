#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 992,
  "TITLE": "Sides of ?: and && / || that need temporaries",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "A side of ?:, or the right of && / ||, whose lowering needs a temporary (a uvec2 divided a component at a time, any() of a bvec, mix() by a bvec, lessThan, a float's faceforward, isnan of a vector, a bit cast of a vector expression, a call returning a struct): the Blink port refused each (the long run's commonest Blink refusal: 26 of 300 programs, 34 of 500); now the side gets temporaries of its own and the ?: or && / || becomes ifs, so only the side GLSL evaluates runs, a call with a side effect included. And a uint %= into an element whose index is an expression (program 444)"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 2,
    "SEED": 992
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

struct S { float a; vec2 b; };
float cnt = 0.0;

S make(float x) {
    cnt += 1.0;
    return S(x, vec2(x * 0.5, cnt));
}

bool tick(bvec2 b) {
    cnt += 0.5;
    return b.x || b.y;
}

vec3 plate(vec2 uv) {
    uvec2 q = uvec2(uv * 4096.0) + uvec2(7u, 3u);
    uvec2 d = uv.x > p_a ? q / ((q & uvec2(15u)) + uvec2(1u)) : q % ((q.yx & uvec2(7u)) + uvec2(1u));
    bool any1 = uv.y > 0.25 || any(bvec4(uv.x > 0.1, uv.y > 0.9, false, uv.x < uv.y));
    vec2 m = uv.x > 0.5 ? uv : mix(uv, uv.yx, bvec2(uv.y > 0.5, true));
    float ff = uv.y < p_a ? faceforward(uv.x, uv.y - 0.5, 0.25) : uv.x;
    bool nan1 = uv.x > 0.75 && any(isnan(uv - vec2(0.5)));
    uvec2 bits = uv.y > 0.5 ? ~q : floatBitsToUint(abs(uv - vec2(0.5)));
    float sa = uv.x < 0.5 ? make(uv.y).b.y : 0.25;
    int k = 0;
    while (k < 3 && tick(lessThan(uv + float(k) * 0.25, vec2(0.75)))) {
        k++;
    }
    uvec2 arr[3] = uvec2[3](q, q.yx, q + uvec2(5u));
    arr[clamp(int(uv.x * 3.0), 0, 2)].x %= (q.y & 15u) + 1u;
    vec3 col = vec3(vec2(d & uvec2(255u)) / 255.0, float(any1) * 0.25 + float(nan1) * 0.5);
    col += vec3(m * 0.25, ff * 0.25);
    col.x += float(bits.x >> 28u) / 30.0 + sa * 0.1;
    col.y += float(k) * 0.1 + cnt * 0.05;
    col.z += float(arr[1].x & 255u) / 1024.0 + float(arr[2].x & 255u) / 1024.0;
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
