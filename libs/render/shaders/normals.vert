#version 450 core
// The normals view, vertex stage: each vertex's view-space position and unit normal.

layout(location = 0) in vec3 a_Position;
layout(location = 1) in vec3 a_Normal;

layout(binding = 0) uniform samplerBuffer u_Transforms; // as in mesh.vert

uniform int u_ObjectBase;
uniform mat4 u_View;

layout(location = 0) out vec3 v_Position;
layout(location = 1) out vec3 v_Normal;

void main() {
    int base = (u_ObjectBase + gl_InstanceID) * 7;
    mat4 world = mat4(texelFetch(u_Transforms, base), texelFetch(u_Transforms, base + 1),
                      texelFetch(u_Transforms, base + 2), texelFetch(u_Transforms, base + 3));
    mat3 normal_matrix = mat3(texelFetch(u_Transforms, base + 4).xyz,
                              texelFetch(u_Transforms, base + 5).xyz,
                              texelFetch(u_Transforms, base + 6).xyz);
    v_Position = (u_View * (world * vec4(a_Position, 1.0))).xyz;
    v_Normal = normalize(normal_matrix * a_Normal);
    gl_Position = vec4(v_Position, 1.0);
}
