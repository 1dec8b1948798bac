#version 300 es
precision highp float;
precision highp int;
/*{
  "FORMA": 1,
  "PLATE": 964,
  "TITLE": "Koch Curve",
  "ORDER": "IMPORTED / SHADERTOY",
  "CREDIT": "knighty",
  "SOURCE": "https://www.shadertoy.com/view/XdcGzH",
  "LICENCE": "public domain (as the source says)",
  "STANDING": "Imported from Shadertoy by forma import: the shader as written, its inputs mapped to the plate's own.",
  "FORMULA": [
    "Shadertoy shader"
  ],
  "PALETTE": "GEOMETRY",
  "PHASE": 0.5,
  "CHECK": {
    "DRAWS": 1,
    "SEED": 964,
    "TIMES": [0, 1.5]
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

// The shader as imported from Shadertoy (forma import shadertoy knighty_koch_curve.glsl); Shadertoy's inputs mapped to the plate's own, as the comment at each declaration says.
//Public domain
const float PI = 3.14159;
const int MaxIter = 14;
//Constants
const float DRadius = 0.7, Width = 1.4, Gamma = 2.2;
const vec3 BackgroundColor = vec3(1.);
const vec3 CurveColor = vec3(0.);

//Global variables
float lambda, ca, sa, lscl;
float aaScale;
float Angle = 60.;
vec2 csa;

// forma import: iTime is u_t, the plate's seconds
void init() {
    Angle = 90. * 0.5 * (1. + sin(u_t + 0.1 * PI));
    float ang = PI / 360. * Angle;
    ca = cos(ang), sa = sin(ang);
    csa = vec2(ca, -sa);
    lambda = 0.5 / (ca * ca);
    lscl = 2. / lambda;
}

float d2hline(vec2 p) {
    float t = max(-1., min(1., p.x));
    p.x -= t;
    return length(p);
}
float DE(vec2 p) {
    float d = 1., r = dot(p, p);
    for (int i = 0; i < MaxIter; i++) {
        p.x = abs(p.x);
        p.x -= 1. - lambda;
        float t = 2. * min(0., dot(p, csa));
        p -= csa * t;
        p.x -= lambda;
        p *= lscl;
        d *= lscl;
        p.x += 1.;
        r = dot(p, p);
    }
    return d2hline(p) / d; //length(p)-1.;
}

float coverageFunction(float t) {
    //this function returns the area of the part of the unit disc that is at the rigth of the verical line x=t.
    //the exact coverage function is:
    //t=clamp(t,-1.,1.); return (acos(t)-t*sqrt(1.-t*t))/PI;
    //this is a good approximation
    return 1. - smoothstep(-1., 1., t);
    //a better approximation:
    //t=clamp(t,-1.,1.); return (t*t*t*t-5.)*t*1./8.+0.5;//but there is no visual difference
}

float coverageLine(float d, float lineWidth, float pixsize) {
    d = d * 1. / pixsize;
    float v1 = (d - 0.5 * lineWidth) / DRadius;
    float v2 = (d + 0.5 * lineWidth) / DRadius;
    return coverageFunction(v1) - coverageFunction(v2);
}

vec3 color(vec2 pos) {
    //getColor2D(vec2 pos) {
    float pixsize = dFdx(pos.x);
    float v = coverageLine(abs(DE(pos)), Width, pixsize);
    return pow(mix(pow(BackgroundColor, vec3(Gamma)), pow(CurveColor, vec3(Gamma)), v), vec3(1. / Gamma));
}
// forma import: iResolution is vec3(u_res, 1.0): the canvas in pixels
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    const float scaleFactor = 1.4;
    vec2 uv = scaleFactor * (fragCoord.xy - 0.5 * u_res) / u_res.y;
    uv.y += 0.5;
    init();
    fragColor = vec4(color(uv), 1.0);
}

// Shadertoy's entry point, called as Shadertoy calls it: fragCoord in pixels from the
// bottom-left, at the pixel centre (the plate's uv runs y-down). uv is a pixel centre on
// every path, so floor() + 0.5 gives Shadertoy's gl_FragCoord to the bit, where uv times
// u_res alone can round a hash's input to a neighbouring float.
vec3 plate(vec2 uv){
    vec2 fragCoord = floor(vec2(uv.x, 1.0 - uv.y) * u_res) + 0.5;
    vec4 colour = vec4(0.0, 0.0, 0.0, 1.0);
    mainImage(colour, fragCoord);
    return colour.rgb;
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
