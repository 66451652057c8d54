#version 450 core
// The plain resolve: clamps linear HDR colour to [0, 1] and encodes it for an 8-bit display.
// ENCODING (srgb_resolve.cpp): 0 the exact sRGB curve, 1 none (a gamma of 1, or a destination
// that encodes sRGB itself on write), 2 a power 1/u_Gamma.

layout(location = 0) in vec2 v_TexCoord;
layout(location = 0) out vec4 o_Color;

layout(binding = 0) uniform sampler2D u_Scene;
uniform float u_Gamma; // ENCODING 2

#ifndef ENCODING
#define ENCODING 0
#endif

void main() {
    vec3 c = clamp(texelFetch(u_Scene, ivec2(gl_FragCoord.xy), 0).rgb, 0.0, 1.0);
#if ENCODING == 0
    o_Color = vec4(mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c)),
                   1.0);
#elif ENCODING == 1
    o_Color = vec4(c, 1.0);
#else
    o_Color = vec4(pow(c, vec3(1.0 / u_Gamma)), 1.0);
#endif
}
