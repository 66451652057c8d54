#version 450 core
// Mesh vertices to view space. Per-object data comes as per-instance attributes (divisor 1) from
// the renderer's instance buffer, so one instanced draw covers every object sharing a mesh.

layout(location = 0) in vec3 a_Position;
layout(location = 1) in vec3 a_Normal;
layout(location = 2) in vec2 a_TexCoord;

// Per object: the world matrix, the view-space normal matrix mat3(transpose(inverse(View *
// World))) computed once per object on the CPU, and the object's slot in u_Materials.
layout(location = 3) in mat4 a_World;        // locations 3-6
layout(location = 7) in mat3 a_NormalMatrix; // locations 7-9
layout(location = 10) in int a_Object;

uniform mat4 u_View;
uniform mat4 u_Projection;

layout(location = 0) out vec3 v_Position; // view space
layout(location = 1) out vec3 v_Normal;   // view space, not normalised
layout(location = 2) out vec2 v_TexCoord;
layout(location = 3) flat out int v_Object;

void main() {
    vec4 view_position = u_View * (a_World * vec4(a_Position, 1.0));
    v_Position = view_position.xyz;
    v_Normal = a_NormalMatrix * a_Normal;
    v_TexCoord = a_TexCoord;
    v_Object = a_Object;
    gl_Position = u_Projection * view_position;
}
