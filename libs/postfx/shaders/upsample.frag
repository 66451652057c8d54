#version 450 core
// One upsample of the bloom chain: a 3x3 tent (1 2 1 / 2 4 2 / 1 2 1, / 16) of bilinear fetches
// one source (coarser) texel apart, added to the finer level by blending (GL_ONE, GL_ONE).

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Source;
uniform vec2 u_InvTarget; // 1 / target size
uniform vec2 u_Texel;     // 1 / source size

void main() {
    vec2 uv = gl_FragCoord.xy * u_InvTarget;
    vec3 sum = textureLod(u_Source, uv, 0.0).rgb * 4.0;
    sum += (textureLod(u_Source, uv + vec2(-u_Texel.x, 0.0), 0.0).rgb +
            textureLod(u_Source, uv + vec2(u_Texel.x, 0.0), 0.0).rgb +
            textureLod(u_Source, uv + vec2(0.0, -u_Texel.y), 0.0).rgb +
            textureLod(u_Source, uv + vec2(0.0, u_Texel.y), 0.0).rgb) *
           2.0;
    sum += textureLod(u_Source, uv - u_Texel, 0.0).rgb + textureLod(u_Source, uv + u_Texel, 0.0).rgb +
           textureLod(u_Source, uv + vec2(-u_Texel.x, u_Texel.y), 0.0).rgb +
           textureLod(u_Source, uv + vec2(u_Texel.x, -u_Texel.y), 0.0).rgb;
    o_Color = vec4(sum * (1.0 / 16.0), 1.0);
}
