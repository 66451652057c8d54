#version 450 core
// Shadow lookups for mesh.frag, linked into the lit mesh program as a second fragment shader
// object (a library of functions, no main). Each returns the fraction of light that reaches the
// fragment, 1 for a light without a shadow map (exactly 1: a scene without shadows is lit as
// before). Filtered edges: 2 x 2 taps, half a texel either side of the lookup point, of hardware
// 2 x 2 percentage-closer filtering (a tent 3 texels wide); one tap for sphere impostors (variant
// IMPOSTOR), which are a few pixels wide.
// Bias, in world units, scaled with the map's texel footprint at the fragment: the lookup point
// moves 1.5 texels along the surface normal, and the stored depth must be nearer by one texel
// plus 2.5 for each unit of the surface's slope seen from the light (tan of the angle between
// the normal and the light, at most 10): the filter's taps reach a texel and a half sideways, and
// a sloped surface climbs that much towards the light there. The course's flat planes (and curved
// meshes) show no acne with that, from straight above to grazing.
// Everything mirrors ShadowBlock in shadow_pass.cpp (std140).

#ifndef MAX_LIGHTS
#define MAX_LIGHTS 16
#endif
#define MAX_SHADOW_MAPS 4

struct ShadowMap2D {
    mat4 matrix; // world -> the light's clip space
    vec4 origin; // xyz: the light's eye (directional: the map's eye point)
    vec4 axis;   // xyz: unit, the way the map looks (directional: from the light)
    vec4 params; // x: 1 = perspective (linear distance), 0 = orthographic; y: near; z: 1 / range;
                 // w: texel footprint (orthographic: world units; perspective: per unit distance)
};
struct ShadowMapCube {
    vec4 position; // xyz: the light
    vec4 params;   // x: 1 / far; w: texel footprint per unit distance
};

layout(std140, binding = 1) uniform Shadows {
    mat4 u_ViewToWorld;
    ivec4 u_ShadowSlot[MAX_LIGHTS]; // per light index: x point (cube), y directional, z spot; -1 none
    ShadowMap2D u_Maps2D[MAX_SHADOW_MAPS];
    ShadowMapCube u_MapsCube[MAX_SHADOW_MAPS];
};

layout(binding = 4) uniform sampler2DArrayShadow u_ShadowMaps2D;
layout(binding = 5) uniform samplerCubeArrayShadow u_ShadowMapsCube;

// Depth bias, in texels, for a surface with normal n lit from the unit direction l.
float slope_bias(vec3 n, vec3 l) {
    float c = clamp(abs(dot(n, l)), 0.05, 1.0);
    return 1.0 + 2.5 * min(sqrt(1.0 - c * c) / c, 10.0);
}

float lookup_2d(int slot, vec3 view_position, vec3 view_normal) {
    ShadowMap2D m = u_Maps2D[slot];
    vec3 p = (u_ViewToWorld * vec4(view_position, 1.0)).xyz;
    vec3 n = normalize(mat3(u_ViewToWorld) * view_normal);
    bool perspective = m.params.x > 0.5;
    float texel = m.params.w * (perspective ? length(p - m.origin.xyz) : 1.0);
    vec3 q = p + n * (1.5 * texel);
    vec4 clip = m.matrix * vec4(q, 1.0);
    if (clip.w <= 0.0) {
        return 1.0;
    }
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) {
        return 1.0; // outside the map (a spot's rim beyond 85 degrees): unshadowed
    }
    vec3 l = perspective ? normalize(m.origin.xyz - p) : -m.axis.xyz;
    float distance = perspective ? length(q - m.origin.xyz) : dot(q - m.origin.xyz, m.axis.xyz);
    float reference = (distance - texel * slope_bias(n, l) - m.params.y) * m.params.z;
#ifdef IMPOSTOR
    // A sphere impostor is a few pixels wide: one tap of hardware 2 x 2 filtering.
    return texture(u_ShadowMaps2D, vec4(uv, float(slot), reference));
#else
    vec2 step = 1.0 / vec2(textureSize(u_ShadowMaps2D, 0).xy);
    float lit = 0.0;
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) {
            vec2 offset = vec2(float(x) - 0.5, float(y) - 0.5);
            lit += texture(u_ShadowMaps2D, vec4(uv + offset * step, float(slot), reference));
        }
    }
    return lit / 4.0;
#endif
}

float lookup_cube(int slot, vec3 view_position, vec3 view_normal) {
    ShadowMapCube m = u_MapsCube[slot];
    vec3 p = (u_ViewToWorld * vec4(view_position, 1.0)).xyz;
    vec3 n = normalize(mat3(u_ViewToWorld) * view_normal);
    float texel = m.params.w * length(p - m.position.xyz);
    vec3 q = p + n * (1.5 * texel);
    vec3 d = q - m.position.xyz;
    float reference = (length(d) - texel * slope_bias(n, normalize(m.position.xyz - p))) * m.params.x;
#ifdef IMPOSTOR
    return texture(u_ShadowMapsCube, vec4(d, float(slot)), reference);
#else
    // Taps around d in the plane across it, one texel apart.
    vec3 a = normalize(cross(d, abs(d.y) < 0.9 * length(d) ? vec3(0, 1, 0) : vec3(1, 0, 0)));
    vec3 b = normalize(cross(d, a));
    float lit = 0.0;
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) {
            vec3 tap = d + (a * (float(x) - 0.5) + b * (float(y) - 0.5)) * texel;
            lit += texture(u_ShadowMapsCube, vec4(tap, float(slot)), reference);
        }
    }
    return lit / 4.0;
#endif
}

float shadow_point(int light, vec3 view_position, vec3 view_normal) {
    int slot = u_ShadowSlot[light].x;
    return slot < 0 ? 1.0 : lookup_cube(slot, view_position, view_normal);
}

float shadow_directional(int light, vec3 view_position, vec3 view_normal) {
    int slot = u_ShadowSlot[light].y;
    return slot < 0 ? 1.0 : lookup_2d(slot, view_position, view_normal);
}

float shadow_spot(int light, vec3 view_position, vec3 view_normal) {
    int slot = u_ShadowSlot[light].z;
    return slot < 0 ? 1.0 : lookup_2d(slot, view_position, view_normal);
}
