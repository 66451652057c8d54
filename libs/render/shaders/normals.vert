#version 450 core
// The normals view, vertex stage: each vertex's view-space position and unit normal.

layout(location = 0) in vec3 a_Position;
layout(location = 1) in vec3 a_Normal;

layout(location = 3) in mat4 a_World; // per instance, as in mesh.vert
layout(location = 7) in mat3 a_NormalMatrix;

uniform mat4 u_View;

layout(location = 0) out vec3 v_Position;
layout(location = 1) out vec3 v_Normal;

void main() {
    v_Position = (u_View * (a_World * vec4(a_Position, 1.0))).xyz;
    v_Normal = normalize(a_NormalMatrix * a_Normal);
    gl_Position = vec4(v_Position, 1.0);
}
