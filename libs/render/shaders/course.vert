#version 450 core
// The course look: OpenGL 2.1's fixed-function lighting (specification section 2.14.1) evaluated
// per vertex in eye space and interpolated across the triangle (Gouraud), as the course's
// reference engine drew. Colours are display values as the scene file gives them (0-255 / 255),
// not linear light; the result is clamped to [0, 1] per vertex, as GL clamps the lit colour
// before rasterisation.
//
//   c = e + a_cm * a_cs
//       + sum over lights of  att * spot * (a_cm * a_cl + max(n.L, 0) d_cm * d_cl
//                                          + [n.L > 0] max(n.h, 0)^s  s_cm * s_cl)
//
// with the course's light model: local viewer off (h = normalize(L + (0, 0, 1))), one-sided,
// directional lights unattenuated (att = 1), spot exponent 0 with a hard cutoff (spot = 1 inside
// the cone, 0 outside), att = 1 / (k_c + k_l d + k_q d^2) for point and spot lights. Normals are
// normalised after the transform (the course's GL_RESCALE_NORMAL for its uniform scales).
// Per-object data and the Lights block are the ones mesh.vert and mesh.frag read.

layout(location = 0) in vec3 a_Position;
layout(location = 1) in vec3 a_Normal;
layout(location = 2) in vec2 a_TexCoord;
// Per object, as mesh.vert: the world matrix, the eye-space normal matrix and the object's slot
// in u_Materials, as per-instance attributes (divisor 1).
layout(location = 3) in mat4 a_World;        // locations 3-6
layout(location = 7) in mat3 a_NormalMatrix; // locations 7-9
layout(location = 10) in int a_Object;

#ifndef MAX_LIGHTS
#define MAX_LIGHTS 16
#endif

layout(binding = 1) uniform samplerBuffer u_Materials; // 5 texels per object (mesh.frag)

struct PointLight {
    vec4 position;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 attenuation;
};
struct DirectionalLight {
    vec4 direction; // unit, towards the light
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
};
struct SpotLight {
    vec4 position;
    vec4 direction; // unit, the way the cone points
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 attenuation;
    vec4 cutoff; // cos(inner), cos(outer): the course look uses the outer one (GL_SPOT_CUTOFF)
};
layout(std140, binding = 0) uniform Lights {
    ivec4 u_LightCounts;
    vec4 u_GlobalAmbient;
    PointLight u_PointLights[MAX_LIGHTS];
    DirectionalLight u_DirectionalLights[MAX_LIGHTS];
    SpotLight u_SpotLights[MAX_LIGHTS];
};

// The number of lights of each kind, compiled in by the renderer (POINT_LIGHTS, DIRECTIONAL_LIGHTS,
// SPOT_LIGHTS: the frame's), as in mesh.frag: the loops unroll, and a kind with none is left out
// (a loop of no iterations stays in llvmpipe's code). Without them, read from the block.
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

uniform mat4 u_View;
uniform mat4 u_Projection;

layout(location = 0) out vec3 v_Position; // eye space (for the explode stage)
layout(location = 1) out vec4 v_Color;    // lit, clamped, display values
layout(location = 2) out vec2 v_TexCoord;
layout(location = 3) flat out float v_Layer;
layout(location = 4) flat out uint v_Id; // the object id for picking (mesh.frag)
// For course.geom: -1 where the world matrix mirrors (its triangles turn clockwise), else 1. The
// linker drops it from the programs without the explode stage.
layout(location = 5) flat out float v_Facing;

vec3 m_diffuse, m_ambient, m_specular;
float m_shininess;

// One light's ambient + diffuse + specular for the unit direction `l` to it.
vec3 light_terms(vec3 n, vec3 l, vec3 ambient, vec3 diffuse, vec3 specular) {
    vec3 c = ambient * m_ambient;
    float n_dot_l = dot(n, l);
    if (n_dot_l > 0.0) {
        vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
        // GL defines x^0 = 1 (GLSL's pow(0, 0) is undefined).
        float s = m_shininess > 0.0 ? pow(max(dot(n, h), 0.0), m_shininess) : 1.0;
        c += n_dot_l * diffuse * m_diffuse + s * specular * m_specular;
    }
    return c;
}

float attenuation(vec4 k, float d) { return 1.0 / (k.x + k.y * d + k.z * d * d); }

void main() {
    mat4 world = a_World;
    mat3 normal_matrix = a_NormalMatrix;
    int mbase = a_Object * 5;
    vec4 t0 = texelFetch(u_Materials, mbase);
    vec4 t1 = texelFetch(u_Materials, mbase + 1);
    m_diffuse = t0.rgb;
    m_shininess = t0.w;
    m_ambient = t1.rgb;
    m_specular = texelFetch(u_Materials, mbase + 2).rgb;
    vec3 emissive = texelFetch(u_Materials, mbase + 3).rgb;

    vec4 eye = u_View * (world * vec4(a_Position, 1.0));
    vec3 p = eye.xyz;
    vec3 n = normal_matrix * a_Normal;
    float len = length(n);
    n = len > 0.0 ? n / len : n;

    vec3 c = emissive + u_GlobalAmbient.rgb * m_ambient;
#if HAS_POINT_LIGHTS
    for (int i = 0; i < POINT_COUNT; ++i) {
        PointLight light = u_PointLights[i];
        vec3 to_light = light.position.xyz - p;
        float d = length(to_light);
        c += attenuation(light.attenuation, d) *
             light_terms(n, to_light / d, light.ambient.rgb, light.diffuse.rgb, light.specular.rgb);
    }
#endif
#if HAS_DIRECTIONAL_LIGHTS
    for (int i = 0; i < DIRECTIONAL_COUNT; ++i) {
        DirectionalLight light = u_DirectionalLights[i];
        c += light_terms(n, light.direction.xyz, light.ambient.rgb, light.diffuse.rgb,
                         light.specular.rgb);
    }
#endif
#if HAS_SPOT_LIGHTS
    for (int i = 0; i < SPOT_COUNT; ++i) {
        SpotLight light = u_SpotLights[i];
        vec3 to_light = light.position.xyz - p;
        float d = length(to_light);
        vec3 l = to_light / d;
        float spot = dot(-l, light.direction.xyz) >= light.cutoff.y ? 1.0 : 0.0;
        c += attenuation(light.attenuation, d) * spot *
             light_terms(n, l, light.ambient.rgb, light.diffuse.rgb, light.specular.rgb);
    }
#endif

    v_Position = p;
    v_Color = vec4(clamp(c, 0.0, 1.0), 1.0);
    v_TexCoord = a_TexCoord;
    v_Layer = t1.w;
    v_Id = uint(texelFetch(u_Materials, mbase + 4).x);
    gl_Position = u_Projection * eye;
    v_Facing = determinant(mat3(a_World)) < 0.0 ? -1.0 : 1.0;
}
