#version 450 core
// The per-pixel rules of the bright pass, shared by bright.frag, prefilter.frag and (scrub)
// composite.frag: a library of functions, no main, linked into their programs as a second
// fragment shader object (each names it on its "links" line; postfx's fullscreen_program()).
// formulas.hpp has the same formulas on the CPU.

uniform float u_Threshold;
uniform float u_Knee; // KNEE

// Non-finite values become black, negatives 0. The exponent all ones is Inf or NaN; tested on
// the bits so that no compiler can fold the test away.
vec3 scrub(vec3 c) {
    uvec3 exponent = floatBitsToUint(c) & 0x7f800000u;
    if (any(equal(exponent, uvec3(0x7f800000u)))) {
        return vec3(0.0);
    }
    return max(c, vec3(0.0));
}

// Rec. 709 luminance of a linear colour.
float luminance(vec3 c) {
    return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

// How much of a pixel of luminance l passes: variant KNEE (a knee > 0) the soft knee, else the
// hard threshold. A define, not a branch on u_Knee: llvmpipe runs both sides of a uniform branch
// under a mask (0.8 ms of the demo's 720p chain prefilter, 16 weights a texel).
float bright_weight(float l) {
#ifdef KNEE
    float x = clamp((l - u_Threshold + u_Knee) / (2.0 * u_Knee), 0.0, 1.0);
    return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
#else
    return l > u_Threshold ? 1.0 : 0.0;
#endif
}
