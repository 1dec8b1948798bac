#version 300 es
precision highp float;
precision highp int;
// A shader that is not a plate: every construct the front end carries, so the parser,
// the type checker (against glslang -i) and the printer are tested on more than the bulb.

uniform vec2 u_res;
uniform float u_t;
out vec4 fragColor;

const int N = 4;
const float WEIGHTS[N] = float[N](0.1, 0.2, 0.3, 0.4);
const uint SEED = 0x9E3779B9u;

struct Hit {
    float t;     // distance along the ray
    vec3 n;
    int id;
};

struct Scene { Hit best; float fog; };

/* uint32 hashing: shifts, xor, multiplication by constants of 2^31 and above */
uint hash(uint x) {
    x ^= x >> 16u;
    x *= 0x7feb352du;
    x ^= x >> 15u;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float hash2(uvec2 p) {
    uint h = hash(p.x ^ hash(p.y + SEED));
    return float(h) / 4294967295.0;
}

// overloads resolved by exact type
float sq(float x) { return x * x; }
vec2 sq(vec2 x) { return x * x; }
int sq(int x) { return x * x; }

mat2 rot(float a) {
    float c = cos(a), s = sin(a);
    return mat2(c, s, -s, c);
}

void bump(inout vec3 p, out float k) {
    p.xz += vec2(0.5, -0.5);
    p.y *= 2.0;
    k = p.x > 0.0 ? 1.0 : -1.0;
}

Hit trace(vec3 ro, vec3 rd) {
    Hit h = Hit(-1.0, vec3(0.0), 0);
    float t = 0.0;
    int i = 0;
    while (i < 32) {
        vec3 p = ro + rd * t;
        float d = length(p) - 1.0;
        if (d < 0.001) {
            h.t = t;
            h.n = normalize(p);
            h.id = 1;
            return h;
        }
        t += d;
        i++;
        if (t > 10.0) break;
    }
    return h;
}

int pick(int k) {
    int r = 0;
    switch (k) {
    case 0:
        r = 3;
        break;
    case 1:
    case 2:
        r = 5;
        break;
    default:
        r = -1;
    }
    return r;
}

vec3 shade(vec2 uv) {
    mat3 m = mat3(1.0, 0.0, 0.0, 0.0, cos(u_t), sin(u_t), 0.0, -sin(u_t), cos(u_t));
    vec3 rd = normalize(m * vec3(uv - 0.5, 1.0));
    vec3 rd2 = normalize(vec3(uv - 0.5, 1.0) * m);
    Scene sc;
    sc.best = trace(vec3(0.0, 0.0, -3.0), rd);
    sc.fog = 0.1;
    vec3 p = rd2;
    float k;
    bump(p, k);
    float acc = 0.0;
    for (int j = 0; j < N; j++) {
        if (j == 2) continue;
        acc += WEIGHTS[j] * sq(float(j));
    }
    int c = 0;
    do {
        c += 1;
    } while (c < 3);
    ivec2 cell = ivec2(floor(uv * 8.0));
    float f = fract(-1.25) + mod(-3.5, 2.0) + step(0.5, uv.x) + smoothstep(0.0, 1.0, uv.y);
    vec2 q = rot(0.3) * uv + uv * rot(0.3);
    float h = hash2(uvec2(cell + 16));
    bvec2 b = lessThan(q, vec2(0.5));
    vec3 col = mix(vec3(h), p.zyx, 0.25) * acc;
    col.rg = sq(col.rg);
    col += sc.best.id > 0 ? sc.best.n * 0.5 + 0.5 : vec3(f * 0.1);
    col.b += any(b) ? float(pick(sq(cell.x) % 3)) * 0.01 : float(c) * 0.01;
    col *= 1.0 - sc.fog * k;
    return clamp(col, 0.0, 1.0);
}

void main() {
    vec2 uv = vec2(gl_FragCoord.x / u_res.x, 1.0 - gl_FragCoord.y / u_res.y);
    fragColor = vec4(shade(uv), 1.0);
}
