#version 450 core
// The bright pass of both blooms: per pixel, non-finite values become black, negatives 0, and
// the colour is weighted by bright_weight(luminance) (formulas.hpp: hard threshold or soft knee).
// scrub() is the same in composite.frag.

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Scene;
uniform float u_Threshold;
uniform float u_Knee; // KNEE

vec3 scrub(vec3 c) {
    // Exponent all ones = Inf or NaN; tested on the bits so no compiler can fold it away.
    uvec3 exponent = floatBitsToUint(c) & 0x7f800000u;
    if (any(equal(exponent, uvec3(0x7f800000u)))) {
        return vec3(0.0);
    }
    return max(c, vec3(0.0));
}

float luminance(vec3 c) {
    return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

// Variant KNEE (a knee > 0): the soft knee; else the hard threshold. A define, not a branch on
// u_Knee: llvmpipe runs both sides of a uniform branch under a mask (0.8 ms of the demo's 720p
// chain prefilter, 16 weights a texel).
float bright_weight(float l) {
#ifdef KNEE
    float x = clamp((l - u_Threshold + u_Knee) / (2.0 * u_Knee), 0.0, 1.0);
    return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
#else
    return l > u_Threshold ? 1.0 : 0.0;
#endif
}

void main() {
    vec3 c = scrub(texelFetch(u_Scene, ivec2(gl_FragCoord.xy), 0).rgb);
    o_Color = vec4(c * bright_weight(luminance(c)), 1.0);
}
