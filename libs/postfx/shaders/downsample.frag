#version 450 core
// One level of the bloom chain: the 13-tap downsample of Jimenez, "Next Generation Post
// Processing in Call of Duty: Advanced Warfare" (SIGGRAPH 2014). The target texel's centre lies
// on a corner of the source grid; each tap is the 2x2 box average around a corner at -2..2
// source texels, and five overlapping groups of four taps are mixed 0.5 (inner) + 4 x 0.125.
//
// KARIS (the first level, reading the bright pass) weighs each group by 1 / (1 + luminance),
// Karis' average, so that single very bright pixels do not flicker into large blobs.
// PREFILTER scrubs and thresholds each tap itself (reading the HDR scene): only measured, for
// Pass::FirstDownsamplePrefilter; it thresholds 2x2 averages, not pixels (docs/postfx.md).

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Source;
uniform vec2 u_InvSource; // 1 / source size

float luminance(vec3 c) {
    return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

#ifdef PREFILTER
uniform float u_Threshold;
uniform float u_Knee;

vec3 scrub(vec3 c) {
    uvec3 exponent = floatBitsToUint(c) & 0x7f800000u;
    if (any(equal(exponent, uvec3(0x7f800000u)))) {
        return vec3(0.0);
    }
    return max(c, vec3(0.0));
}

float bright_weight(float l) {
    if (u_Knee <= 0.0) {
        return l > u_Threshold ? 1.0 : 0.0;
    }
    float x = clamp((l - u_Threshold + u_Knee) / (2.0 * u_Knee), 0.0, 1.0);
    return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
}
#endif

vec3 box(int ox, int oy) {
    vec3 c = textureLod(u_Source, (2.0 * gl_FragCoord.xy + vec2(ox, oy)) * u_InvSource, 0.0).rgb;
#ifdef PREFILTER
    c = scrub(c);
    c *= bright_weight(luminance(c));
#endif
    return c;
}

void main() {
    vec3 a = box(-2, 2), b = box(0, 2), c = box(2, 2);
    vec3 d = box(-1, 1), e = box(1, 1);
    vec3 f = box(-2, 0), g = box(0, 0), h = box(2, 0);
    vec3 i = box(-1, -1), j = box(1, -1);
    vec3 k = box(-2, -2), l = box(0, -2), m = box(2, -2);
    vec3 groups[5] = vec3[5]((d + e + i + j) * 0.25, (a + b + f + g) * 0.25, (b + c + g + h) * 0.25,
                             (f + g + k + l) * 0.25, (g + h + l + m) * 0.25);
    const float weights[5] = float[5](0.5, 0.125, 0.125, 0.125, 0.125);
    vec3 sum = vec3(0.0);
    float total = 0.0;
    for (int n = 0; n < 5; ++n) {
#ifdef KARIS
        float w = weights[n] / (1.0 + luminance(groups[n]));
#else
        float w = weights[n];
#endif
        sum += groups[n] * w;
        total += w;
    }
    o_Color = vec4(sum / total, 1.0);
}
