#version 450 core
// One upsample of the bloom chain, added to the finer level by blending (GL_ONE, GL_ONE): four
// bilinear fetches half a source (coarser) texel away diagonally, averaged. Per axis that is
// the bilinear hat convolved with two taps 1/2 apart, the weights 1/4, 1/2, 1/4 at -1, 0, 1
// coarse texels (a 3x3 tent 1 2 1 / 2 4 2 / 1 2 1 on the coarse grid, linear in between) for 4
// fetches instead of the 9 of a tent of bilinear taps.

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Source;
uniform vec2 u_InvTarget; // 1 / target size
uniform vec2 u_Texel;     // 1 / source size

void main() {
    vec2 uv = gl_FragCoord.xy * u_InvTarget;
    vec2 h = 0.5 * u_Texel;
    vec3 sum = textureLod(u_Source, uv + vec2(-h.x, -h.y), 0.0).rgb +
               textureLod(u_Source, uv + vec2(h.x, -h.y), 0.0).rgb +
               textureLod(u_Source, uv + vec2(-h.x, h.y), 0.0).rgb +
               textureLod(u_Source, uv + vec2(h.x, h.y), 0.0).rgb;
    o_Color = vec4(sum * 0.25, 1.0);
}
