#version 450 core
// A texelFetch copy: the cheapest full-screen pass, the floor every other pass is measured
// against. With BRIGHT_OUTPUT it also writes the report's thresholded colour to a second
// attachment, standing in for a lighting pass with the bright pass fused in as a second colour
// attachment (benchmarks only: it is how that choice was measured).

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Source;

#ifdef BRIGHT_OUTPUT
layout(location = 1) out vec4 o_Bright;
uniform float u_Threshold;
#endif

void main() {
    vec4 c = texelFetch(u_Source, ivec2(gl_FragCoord.xy), 0);
    o_Color = c;
#ifdef BRIGHT_OUTPUT
    float brightness = dot(c.rgb, vec3(0.2126, 0.7152, 0.0722));
    o_Bright = brightness > u_Threshold ? vec4(c.rgb, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
#endif
}
