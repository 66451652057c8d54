#version 450 core
// Blinn-Phong in view space for point, directional and spot lights, plus a global ambient term,
// the material's emissive colour and texture modulation. Writes linear (HDR) colour.
// Variant UNLIT: every fragment is u_UnlitColor (the wireframe view).
// Both write the object id for picking to location 1 and tint the selected object (pick_output).

layout(location = 0) in vec3 g_Position;
layout(location = 1) in vec3 g_Normal;
layout(location = 2) in vec2 g_TexCoord;
layout(location = 3) flat in int g_Object;
layout(location = 4) flat in vec2 g_Impostor; // mesh.vert

layout(location = 0) out vec4 o_Color;
layout(location = 1) out uint o_Object; // FrameInput::draws index + 1 (an R32Ui attachment)

// Per object, 5 texels: (diffuse, shininess), (ambient, texture layer or -1), (specular,
// opacity), (emissive, alpha rule: -1 opaque, -2 blend, >= 0 the mask's cutoff), (id, emissive
// texture layer or -1, 0, 0).
layout(binding = 1) uniform samplerBuffer u_Materials;

uniform uint u_Highlight; // the selected object's id, 0 = none
uniform vec3 u_HighlightColor;
uniform float u_HighlightStrength;

// Writes the object id and returns `color`, tinted when this is the selected object.
vec3 pick_output(vec3 color) {
    uint id = uint(texelFetch(u_Materials, g_Object * 5 + 4).x);
    o_Object = id;
    return id == u_Highlight ? mix(color, u_HighlightColor, u_HighlightStrength) : color;
}

#ifdef UNLIT

uniform vec3 u_UnlitColor;

void main() { o_Color = vec4(pick_output(u_UnlitColor), 1.0); }

#else

#ifndef MAX_LIGHTS
#define MAX_LIGHTS 16
#endif

layout(binding = 2) uniform sampler2DArray u_Textures;
layout(binding = 6) uniform sampler2DArray u_EmissiveTextures;

// A texel of `layer`: at the fragment's coordinates, or for a sphere impostor (variant
// IMPOSTOR: a point a few pixels wide, mesh.vert) the texture's mean colour, its coarsest mipmap
// level.
vec4 sample_layer(sampler2DArray textures, float layer) {
#ifdef IMPOSTOR
    return textureLod(textures, vec3(0.5, 0.5, layer), 64.0);
#else
    return texture(textures, vec3(g_TexCoord, layer));
#endif
}

// Everything in view space; colours linear. std140, mirrored by LightBlock in renderer_impl.hpp.
struct PointLight {
    vec4 position;    // xyz
    vec4 ambient;     // rgb
    vec4 diffuse;     // rgb
    vec4 specular;    // rgb
    vec4 attenuation; // constant, linear, quadratic
};
struct DirectionalLight {
    vec4 direction; // xyz, unit, towards the light
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
};
struct SpotLight {
    vec4 position;    // xyz
    vec4 direction;   // xyz, unit, the way the cone points
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 attenuation; // constant, linear, quadratic
    vec4 cutoff;      // cos(inner), cos(outer)
};

layout(std140, binding = 0) uniform Lights {
    ivec4 u_LightCounts; // points, directionals, spots
    vec4 u_GlobalAmbient;
    PointLight u_PointLights[MAX_LIGHTS];
    DirectionalLight u_DirectionalLights[MAX_LIGHTS];
    SpotLight u_SpotLights[MAX_LIGHTS];
};

// The number of lights of each kind: compiled in by the renderer's lit variants (POINT_LIGHTS,
// DIRECTIONAL_LIGHTS, SPOT_LIGHTS: the frame's; also into its explode variant), so that the loops
// below unroll; without them (the file compiled alone, as the shader validator's plain run does)
// read from the block. A kind with none is left out by the preprocessor: a loop of no
// iterations stays in llvmpipe's code (Mesa 22.3), and the empty directional and spot loops made
// the demo's scene pass 1.8 ms slower (its 4 800 impostors, docs/PERFORMANCE.md).
// (HAS_*: whether a kind's loop is there; GLSL's #if may not name an undefined macro.)
#ifdef POINT_LIGHTS
#define POINT_COUNT POINT_LIGHTS
#define DIRECTIONAL_COUNT DIRECTIONAL_LIGHTS
#define SPOT_COUNT SPOT_LIGHTS
#define HAS_POINT_LIGHTS (POINT_LIGHTS > 0)
#define HAS_DIRECTIONAL_LIGHTS (DIRECTIONAL_LIGHTS > 0)
#define HAS_SPOT_LIGHTS (SPOT_LIGHTS > 0)
#else
#define POINT_COUNT u_LightCounts.x
#define DIRECTIONAL_COUNT u_LightCounts.y
#define SPOT_COUNT u_LightCounts.z
#define HAS_POINT_LIGHTS 1
#define HAS_DIRECTIONAL_LIGHTS 1
#define HAS_SPOT_LIGHTS 1
#endif

struct Material {
    vec3 diffuse;
    vec3 ambient;
    vec3 specular;
    vec3 emissive;
    float shininess;
    float layer;
};

// Diffuse plus specular for a unit direction to the light; no specular where the surface faces
// away from the light (as fixed-function GL). pow(x, 0) is 1 there, also as fixed-function GL.
vec3 diffuse_specular(vec3 n, vec3 l, vec3 v, vec3 light_diffuse, vec3 light_specular,
                      Material m) {
    float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0) {
        return vec3(0.0);
    }
    vec3 h = normalize(l + v);
    float s = m.shininess > 0.0 ? pow(max(dot(n, h), 0.0), m.shininess) : 1.0;
    return n_dot_l * light_diffuse * m.diffuse + s * light_specular * m.specular;
}

float attenuation(vec4 k, float d) { return 1.0 / (k.x + k.y * d + k.z * d * d); }

#ifdef SHADOWS
// shadows.frag, linked alongside: the fraction of light i reaching the fragment (1 unshadowed).
float shadow_point(int light, vec3 view_position, vec3 view_normal);
float shadow_directional(int light, vec3 view_position, vec3 view_normal);
float shadow_spot(int light, vec3 view_position, vec3 view_normal);
#else
// A frame without shadow maps (no light casts, or shadows off): every light reaches everything.
float shadow_point(int light, vec3 view_position, vec3 view_normal) { return 1.0; }
float shadow_directional(int light, vec3 view_position, vec3 view_normal) { return 1.0; }
float shadow_spot(int light, vec3 view_position, vec3 view_normal) { return 1.0; }
#endif

void main() {
    int base = g_Object * 5;
    vec4 t0 = texelFetch(u_Materials, base);
    vec4 t1 = texelFetch(u_Materials, base + 1);
    vec4 t2 = texelFetch(u_Materials, base + 2);
    vec4 t3 = texelFetch(u_Materials, base + 3);
    Material m = Material(t0.rgb, t1.rgb, t2.rgb, t3.rgb, t0.w, t1.w);

    vec3 position = g_Position;
    vec3 n;
#ifdef IMPOSTOR
    {
        // The pixel's place on the sphere's outline (gl_PointCoord runs down the point), the
        // sphere's surface there seen from the eye: pixels whose centre is outside are not drawn.
        vec2 c = (gl_PointCoord * 2.0 - 1.0) * g_Impostor.y;
        c.y = -c.y;
        float rr = dot(c, c);
        if (rr > 1.0) {
            discard;
        }
        vec3 w = normalize(-g_Position);
        vec3 across = cross(vec3(0.0, 1.0, 0.0), w);
        vec3 u = dot(across, across) > 1e-6 ? normalize(across) : vec3(1.0, 0.0, 0.0);
        n = c.x * u + c.y * cross(w, u) + sqrt(1.0 - rr) * w;
        position = g_Position + n * g_Impostor.x;
    }
#else
    n = normalize(g_Normal);
#endif
    vec3 v = normalize(-position);
    vec3 color = u_GlobalAmbient.rgb * m.ambient;

#if HAS_POINT_LIGHTS
    for (int i = 0; i < POINT_COUNT; ++i) {
        PointLight light = u_PointLights[i];
        vec3 to_light = light.position.xyz - position;
        float d = length(to_light);
        vec3 l = to_light / d;
        color += (light.ambient.rgb * m.ambient +
                  diffuse_specular(n, l, v, light.diffuse.rgb, light.specular.rgb, m) *
                      shadow_point(i, position, n)) *
                 attenuation(light.attenuation, d);
    }
#endif
#if HAS_DIRECTIONAL_LIGHTS
    for (int i = 0; i < DIRECTIONAL_COUNT; ++i) {
        DirectionalLight light = u_DirectionalLights[i];
        color += light.ambient.rgb * m.ambient +
                 diffuse_specular(n, light.direction.xyz, v, light.diffuse.rgb,
                                  light.specular.rgb, m) *
                     shadow_directional(i, position, n);
    }
#endif
#if HAS_SPOT_LIGHTS
    for (int i = 0; i < SPOT_COUNT; ++i) {
        SpotLight light = u_SpotLights[i];
        vec3 to_light = light.position.xyz - position;
        float d = length(to_light);
        vec3 l = to_light / d;
        // Cosine between the cone axis and the direction from the light to the fragment.
        float theta = dot(-l, light.direction.xyz);
        float inner = light.cutoff.x;
        float outer = light.cutoff.y;
        float intensity = inner > outer ? clamp((theta - outer) / (inner - outer), 0.0, 1.0)
                                        : (theta >= outer ? 1.0 : 0.0);
        // The light's ambient term ignores the cone, so a spot never leaves total darkness.
        color += (light.ambient.rgb * m.ambient +
                  intensity * shadow_spot(i, position, n) *
                      diffuse_specular(n, l, v, light.diffuse.rgb, light.specular.rgb, m)) *
                 attenuation(light.attenuation, d);
    }
#endif

    // The emission: without an emissive texture the factor, added before the texture modulation
    // (which dims it too: the fixed-function rule); with one, the factor times it, added after.
    // Textures are sampled whether the material has one or not and the result selected, not
    // branched on (llvmpipe runs both sides of a branch anyway); layer -1 reads layer 0, unused.
    // Variant EMISSIVE_TEXTURES: some material of the frame has an emissive texture.
#ifdef EMISSIVE_TEXTURES
    float emissive_layer = texelFetch(u_Materials, base + 4).y;
    bool emissive_textured = emissive_layer >= 0.0;
    vec3 emissive_texel = sample_layer(u_EmissiveTextures, max(emissive_layer, 0.0)).rgb;
#else
    const bool emissive_textured = false;
    const vec3 emissive_texel = vec3(0.0);
#endif
    color += emissive_textured ? vec3(0.0) : m.emissive;
    vec4 sampled = sample_layer(u_Textures, max(m.layer, 0.0));
    vec4 texel = m.layer >= 0.0 ? sampled : vec4(1.0);
    color *= texel.rgb;
    float alpha = t2.w * texel.a;
    color += emissive_textured ? m.emissive * emissive_texel : vec3(0.0);
    // The alpha rule (renderer.cpp): a mask drops what is below its cutoff, a blend keeps alpha.
    if (t3.w >= 0.0 && alpha < t3.w) {
        discard;
    }
    o_Color = vec4(pick_output(color), t3.w == -2.0 ? alpha : 1.0);
}

#endif
