#version 450 core
// Mesh vertices to view space. Per-object data comes from texture buffers indexed by
// u_ObjectBase + gl_InstanceID, so one instanced draw covers every object sharing a mesh.

layout(location = 0) in vec3 a_Position;
layout(location = 1) in vec3 a_Normal;
layout(location = 2) in vec2 a_TexCoord;

// Per object, 7 texels: the world matrix (4 columns), then the view-space normal matrix
// mat3(transpose(inverse(View * World))) as 3 columns, computed once per object on the CPU.
layout(binding = 0) uniform samplerBuffer u_Transforms;

uniform int u_ObjectBase;
uniform mat4 u_View;
uniform mat4 u_Projection;

layout(location = 0) out vec3 v_Position; // view space
layout(location = 1) out vec3 v_Normal;   // view space, not normalised
layout(location = 2) out vec2 v_TexCoord;
layout(location = 3) flat out int v_Object;

void main() {
    int object = u_ObjectBase + gl_InstanceID;
    int base = object * 7;
    mat4 world = mat4(texelFetch(u_Transforms, base), texelFetch(u_Transforms, base + 1),
                      texelFetch(u_Transforms, base + 2), texelFetch(u_Transforms, base + 3));
    mat3 normal_matrix = mat3(texelFetch(u_Transforms, base + 4).xyz,
                              texelFetch(u_Transforms, base + 5).xyz,
                              texelFetch(u_Transforms, base + 6).xyz);
    vec4 view_position = u_View * (world * vec4(a_Position, 1.0));
    v_Position = view_position.xyz;
    v_Normal = normal_matrix * a_Normal;
    v_TexCoord = a_TexCoord;
    v_Object = object;
    gl_Position = u_Projection * view_position;
}
