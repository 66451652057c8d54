#version 450 core
// Composite and tone map in one pass: scene (scrubbed) + strength * bloom, times exposure, a tone
// curve, then value^(1 / gamma). BLOOM_FULL reads a full-size bloom texel for texel (ping-pong);
// BLOOM_CHAIN samples the chain's quarter-size level 0 bilinearly; neither: no bloom. (A 3x3 tent
// here, 9 fetches at full size, measured 6 copy passes on llvmpipe: more than the whole rest of
// the chain. The chain's own tent upsamples already smooth level 0.)

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Scene;
layout(binding = 1) uniform sampler2D u_Bloom;
uniform float u_Strength;   // the chain's is already divided by its level count
uniform float u_Exposure;
uniform float u_InvGamma;   // ENCODING 2: 1 / gamma
uniform vec2 u_InvSize;     // BLOOM_CHAIN: level-0 texture coordinates per output pixel

// Always defined by the pipeline (composite()); the defaults keep the file compilable alone, since
// GLSL's #if may not name an undefined macro.
#ifndef TONE_MAPPER
#define TONE_MAPPER 1
#endif
#ifndef ENCODING
#define ENCODING 2
#endif

// links: bright_weight.frag
vec3 scrub(vec3 c);

vec3 bloom() {
#if defined(BLOOM_FULL)
    return texelFetch(u_Bloom, ivec2(gl_FragCoord.xy), 0).rgb;
#elif defined(BLOOM_CHAIN)
    return textureLod(u_Bloom, gl_FragCoord.xy * u_InvSize, 0.0).rgb;
#else
    return vec3(0.0);
#endif
}

void main() {
    vec3 x = (scrub(texelFetch(u_Scene, ivec2(gl_FragCoord.xy), 0).rgb) + u_Strength * bloom()) *
             u_Exposure;
    // TONE_MAPPER (settings.hpp's ToneMapper): 0 none, 1 exposure, 2 reinhard, 3 aces.
#if TONE_MAPPER == 1
    vec3 mapped = vec3(1.0) - exp(-x);
#elif TONE_MAPPER == 2
    vec3 mapped = x / (vec3(1.0) + x);
#elif TONE_MAPPER == 3
    vec3 mapped = clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
#else
    vec3 mapped = x;
#endif
    // ENCODING: 0 the exact sRGB curve (as render's resolve.frag), 1 none, 2 value^(1 / gamma).
#if ENCODING == 0
    vec3 c = clamp(mapped, 0.0, 1.0);
    vec3 encoded = mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
#elif ENCODING == 1
    vec3 encoded = mapped;
#else
    vec3 encoded = pow(mapped, vec3(u_InvGamma));
#endif
    o_Color = vec4(encoded, 1.0);
}
