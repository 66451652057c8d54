#version 450 core
// The plain resolve: clamps linear HDR colour to [0, 1] and encodes it for an 8-bit display,
// with the exact sRGB curve (u_Gamma <= 0) or a power 1/u_Gamma.

layout(location = 0) in vec2 v_TexCoord;
layout(location = 0) out vec4 o_Color;

layout(binding = 0) uniform sampler2D u_Scene;
uniform float u_Gamma;

vec3 srgb_encode(vec3 c) {
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
    vec3 c = clamp(texelFetch(u_Scene, ivec2(gl_FragCoord.xy), 0).rgb, 0.0, 1.0);
    o_Color = vec4(u_Gamma > 0.0 ? pow(c, vec3(1.0 / u_Gamma)) : srgb_encode(c), 1.0);
}
