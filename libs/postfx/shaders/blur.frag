#version 450 core
// One direction of the report's separable Gaussian (weights 0.227027, 0.1945946, 0.1216216,
// 0.054054, 0.016216). Plain: 9 taps at 0, +-1..4 steps. LINEAR_TAPS: taps 1+2 and 3+4 merged
// into one bilinear fetch each side (5 fetches); exact when a step is one texel.

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Source;
uniform vec2 u_InvSize; // 1 / target size (= source size)
uniform vec2 u_Step;    // one tap step in texture coordinates: direction * tap_offset / size

#ifdef LINEAR_TAPS
#define TAPS 3
#else
#define TAPS 5
#endif
uniform float u_Weights[TAPS];
uniform float u_Offsets[TAPS]; // in steps

void main() {
    vec2 uv = gl_FragCoord.xy * u_InvSize;
    vec3 result = textureLod(u_Source, uv, 0.0).rgb * u_Weights[0];
    for (int i = 1; i < TAPS; ++i) {
        vec2 d = u_Step * u_Offsets[i];
        result += (textureLod(u_Source, uv + d, 0.0).rgb + textureLod(u_Source, uv - d, 0.0).rgb) *
                  u_Weights[i];
    }
    o_Color = vec4(result, 1.0);
}
