#version 450 core
// One level of the bloom chain below the first (prefilter.frag makes the first): the 13-tap
// downsample of Jimenez, "Next Generation Post Processing in Call of Duty: Advanced Warfare"
// (SIGGRAPH 2014). The target texel's centre lies on a corner of the source grid; each tap is
// the 2x2 box average around a corner at -2..2 source texels, and five overlapping groups of
// four taps are mixed 0.5 (inner) + 4 x 0.125.

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Source;
uniform vec2 u_InvSource; // 1 / source size

vec3 box(int ox, int oy) {
    return textureLod(u_Source, (2.0 * gl_FragCoord.xy + vec2(ox, oy)) * u_InvSource, 0.0).rgb;
}

void main() {
    vec3 a = box(-2, 2), b = box(0, 2), c = box(2, 2);
    vec3 d = box(-1, 1), e = box(1, 1);
    vec3 f = box(-2, 0), g = box(0, 0), h = box(2, 0);
    vec3 i = box(-1, -1), j = box(1, -1);
    vec3 k = box(-2, -2), l = box(0, -2), m = box(2, -2);
    // 0.5 * (d + e + i + j) / 4 + 0.125 * each corner group of four, expanded.
    vec3 sum = (d + e + i + j) * 0.125 + (a + c + k + m) * 0.03125 + (b + f + h + l) * 0.0625 +
               g * 0.125;
    o_Color = vec4(sum, 1.0);
}
