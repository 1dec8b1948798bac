#version 300 es
precision highp float;
/*{
  "FORMA": 1,
  "PLATE": 1099,
  "TITLE": "What pasted Shadertoy shaders wrote, each once ported wrong or invalid",
  "CREDIT": "FORMA test plate",
  "STANDING": "A test of the transpiler, not a plate of the atlas.",
  "FORMULA": [
    "A sweep of 120 public Shadertoy shaders (docs/importers.md) found each of these emitted invalid by a back end, or refused by the front end though GLSL ES 3.00 has it: vec3(v4) and vec3(v2, v2), which drop components (WGSL's constructors take exactly theirs); a local named like the function that initialises it (C++'s name begins before its initialiser); a builtin's value dropped (WGSL's are @must_use); a function whose end is reachable (WGSL refuses one); a local const as an array's size (a WGSL let cannot be one); a const local array (Blink sets its elements one by one); arrays declared without a size, on the name and on the type; the name _ (WGSL reserves it); texture() with a bias; a file-scope array without a value (Blink refused it); an image input read only where plate() never goes (the Blink run was given an input its kernel lacks); a struct and its variable in one statement, the negation of a uint and a block comment closed on a line comment marker (WGSL's were invalid); a struct's field named like a struct (the front end refused it: a sweep's material material;)"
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

precision highp int;
precision highp sampler2D;
uniform sampler2D i_tex;  // {"LABEL": "an image, read with a bias", "WRAP": "repeat"}
uniform sampler2D i_unread;  // {"LABEL": "an image only a function nobody calls reads", "WRAP": "clamp"}

vec3 unused() {
    return texture(i_unread, vec2(0.5)).rgb;  // no port reads this input
}

float side(vec2 p) {
    // reaches its end only where p.x is exactly 0.5, which no pixel centre is
    if (p.x > 0.5) {
        return 0.25;
    } else if (p.x < 0.5) {
        return 0.75;
    }
}

vec3 marks[2];  // at file scope without a value (Blink: each element starts at 0)

struct Light {
    vec2 pos;
    float power;
} light;  // a struct and its variable in one statement (WGSL declares them apart)

struct Lamp {
    Light Light;  // a field named like a struct: its names are the struct's own
    float gain;
};

vec3 glow(vec2 p) {
    return vec3(p, 1.0 - p.x);
}

vec3 plate(vec2 uv) {
    vec4 c4 = vec4(uv, 0.25, 0.5);
    vec3 a = vec3(c4);                    // drops w
    vec3 b = vec3(uv.yx, c4.zw);          // drops the last w
    clamp(a, 0.0, 1.0);                   // a value nobody reads
    vec3 glow = glow(uv * 0.5);           // the function, then the variable
    const int N = 3;
    float w[N] = float[N](0.1, 0.2, 0.3);
    const vec3[3] tints = vec3[3](vec3(0.9, 0.3, 0.2), vec3(0.2, 0.8, 0.4), vec3(0.3, 0.4, 0.9));
    float steps[] = float[](0.2, 0.5, 0.8);
    vec2[] corners = vec2[](vec2(0.0), vec2(1.0));
    float _ = w[int(uv.x * 2.99)] + side(uv) * 0.5;
    vec3 img = texture(i_tex, uv * 2.0, -1.0).rgb;
    marks[1] = vec3(uv.x * 0.5);
    light = Light(vec2(0.5), 0.25);
    uvec2 cell = uvec2(uv * 8.0);
    cell.x = -cell.x;  // wraps, as 0u - x (WGSL has no negation of a u32)
    /* a block comment the author closed on a line comment's marker
    col += 1.0;
    //*/
    vec3 col = a * 0.3 + b * 0.2 + glow * 0.2 + tints[int(uv.y * 2.99)] * _ * 0.5;
    col += steps[int(uv.x * 2.99)] * 0.1 + distance(uv, corners[1]) * 0.05 + img * 0.1;
    Lamp lamp = Lamp(light, 0.5);
    return col + marks[1] * 0.1 + light.power * distance(uv, light.pos) * 0.1
        + float(cell.x >> 28u) * 0.01 + lamp.Light.power * lamp.gain * 0.1;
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
