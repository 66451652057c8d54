#version 450 core
// The sky seen along each pixel's view direction, with the camera's rotation only (the sky is
// infinitely far away). Writes linear colour: the images are sRGB textures, decoded by sampling.
// Variant EQUIRECT: one equirectangular image; otherwise a cube map.

layout(location = 0) out vec4 o_Color;

// inverse(projection * mat4(mat3(view))): clip space to a world direction.
uniform mat4 u_InverseRotationProjection;
uniform vec2 u_Viewport; // pixels

#ifdef EQUIRECT
layout(binding = 3) uniform sampler2D u_Sky;
#else
layout(binding = 3) uniform samplerCube u_Sky;
#endif

const float PI = 3.14159265358979;

void main() {
    vec2 ndc = gl_FragCoord.xy / u_Viewport * 2.0 - 1.0;
    vec4 far_point = u_InverseRotationProjection * vec4(ndc, 1.0, 1.0);
    vec3 dir = normalize(far_point.xyz / far_point.w);
#ifdef EQUIRECT
    // Longitude: the image's centre column looks down -Z, +X a quarter to the right; latitude:
    // the top row looks up +Y. One level (no mipmaps): the wrap in u would make a seam.
    float u = atan(dir.x, -dir.z) / (2.0 * PI) + 0.5;
    float v = acos(clamp(dir.y, -1.0, 1.0)) / PI;
    o_Color = vec4(textureLod(u_Sky, vec2(u, v), 0.0).rgb, 1.0);
#else
    o_Color = vec4(texture(u_Sky, dir).rgb, 1.0);
#endif
}
