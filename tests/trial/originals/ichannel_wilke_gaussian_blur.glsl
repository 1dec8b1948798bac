// Gaussian Blur via 2D Low Discrepancy Sequence
// Claus O. Wilke, Feb. 2023
// Licensed CC0, https://creativecommons.org/share-your-work/public-domain/cc0/

// This shader uses the R2 curve described here:
// http://extremelearning.com.au/unreasonable-effectiveness-of-quasirandom-sequences/
// See also: https://www.shadertoy.com/view/dlSXDc

// Plastic constant, https://en.wikipedia.org/wiki/Plastic_number
const float phi2 = pow((9. + sqrt(69.)) / 18., 1./3.) + pow((9. - sqrt(69.)) / 18., 1./3.); 

// Calculate R2 for index i
vec2 getR2(float i) {
    // We're using 1 - 1/phi instead of 1/phi for higher precision,
    // as explained here: https://www.shadertoy.com/view/mts3zN
    const float C1 = 1. - 1. / phi2;
    const float C2 = 1. - 1. / (phi2 * phi2);

    return vec2(fract(i * C1), fract(i * C2));
}

// Taken from: https://www.shadertoy.com/view/Nsjczt by Matt Ebb
// Modified version of https://www.shadertoy.com/view/WldXR4
// by TinyTexel
// License: CC0 (https://creativecommons.org/publicdomain/zero/1.0/)

uint hilbert_idx(uvec2 uv, uint offset)
{
    // Hilbert curve:
    uint C = 0xB4361E9Cu;// cost lookup
    uint P = 0xEC7A9107u;// pattern lookup
    
    uv += uint(offset) * uvec2(2447445397u, 3242174893u);
    
    uint c = 0u;// accumulated cost
    uint p = 0u;// current pattern

    const uint N = 7u;// tile size = 2^N
    for(uint i = N; --i < N;)
    {
        uvec2 m = (uv >> i) & 1u;// local uv
        uint n = m.x ^ (m.y << 1u);// linearized local uv
        uint o = (p << 3u) ^ (n << 1u);// offset into lookup tables
        c += ((C >> o) & 3u) << (i << 1u);// accu cost (scaled by layer)
        p = (P >> o) & 3u;// update pattern
    }
    
    return c;
}


void mainImage( out vec4 fragColor, in vec2 fragCoord )
{
    vec2 uv = fragCoord/iResolution.xy;

    float N = 100.; // number of samples
    float dmax = 0.02 * (1.01 + sin(0.5 * iTime + 0.5)); // max blur distance
    float sigma = dmax / 2.5;
    sigma *= sigma;
    
    vec3 col = vec3(0);
    float weight = 0.;
    if (uv.x > 0.5) {
        float idx = mod(float(hilbert_idx(uvec2(fragCoord), 0u)), 100000.);
        vec2 uvoff = dmax * (getR2(float(idx)) - 0.5);
        float bw = exp(-dot(uvoff, uvoff) / sigma);
        col += bw * texture(iChannel0, uv + uvoff).rgb;
        weight += bw;
    } else {
        float idx = mod(float(hilbert_idx(uvec2(fragCoord), 0u)), 100000.);
        for (float i = 0.; i < N; i++) {
            vec2 uvoff = dmax * (getR2(idx + i) - 0.5);
            float bw = exp(-dot(uvoff, uvoff) / sigma);
            col += bw * texture(iChannel0, uv + uvoff).rgb;
            weight += bw;
        }
    }
    col /= weight;
    col *= smoothstep(0.0008, 0.0012, abs(uv.x - 0.5));
       
    fragColor = vec4(col, 1.0);
}