#version 450 core
// The chain's first pass: the bright pass fused into the downsample to quarter size. Each
// level-0 texel reads the 4x4 scene texels under it one by one (texelFetch), so the scrub and
// the threshold/knee act on pixels exactly as bright.frag does (a NaN blanks only itself, a
// lone bright pixel keeps its light), and averages them.
//
// KARIS weighs each pixel by 1 / (1 + luminance) (Karis' average, per pixel), so that a single
// very bright pixel does not flicker into a large blob.

layout(location = 0) out vec4 o_Color;
layout(binding = 0) uniform sampler2D u_Scene;
// links: bright_weight.frag
vec3 scrub(vec3 c);
float luminance(vec3 c);
float bright_weight(float l);

vec3 sum = vec3(0.0);
float total = 0.0;

void add(ivec2 texel) {
    vec3 c = scrub(texelFetch(u_Scene, texel, 0).rgb);
    float l = luminance(c);
    c *= bright_weight(l);
#ifdef KARIS
    float w = 1.0 / (1.0 + luminance(c));
#else
    float w = 1.0;
#endif
    sum += c * w;
    total += w;
}

void main() {
    // The level is ceil(size / 4): past an edge the clamp fetches the last column or row again
    // (an average of the texels there, each counted as often as the edge repeats it).
    ivec2 p = 4 * ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(u_Scene, 0) - 1;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            add(min(p + ivec2(x, y), last));
        }
    }
    o_Color = vec4(sum / total, 1.0);
}
