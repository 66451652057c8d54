#version 450 core
// The bright pass of both blooms: per pixel, non-finite values become black, negatives 0, and
// the colour is weighted by bright_weight(luminance) (bright_weight.frag: hard threshold or soft
// knee).

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Scene;
// links: bright_weight.frag
vec3 scrub(vec3 c);
float luminance(vec3 c);
float bright_weight(float l);

void main() {
    vec3 c = scrub(texelFetch(u_Scene, ivec2(gl_FragCoord.xy), 0).rgb);
    o_Color = vec4(c * bright_weight(luminance(c)), 1.0);
}
