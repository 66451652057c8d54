#version 450 core
// The shadow pass: mesh vertices into a light's clip space. Per-object world matrices come from
// the same texture buffer as mesh.vert's (u_ObjectBase + gl_InstanceID, 7 texels an object).

layout(location = 0) in vec3 a_Position;

layout(binding = 0) uniform samplerBuffer u_Transforms;

uniform int u_ObjectBase;
uniform mat4 u_LightViewProjection; // world -> the light's clip space

layout(location = 0) out vec3 v_World;

void main() {
    int base = (u_ObjectBase + gl_InstanceID) * 7;
    mat4 world = mat4(texelFetch(u_Transforms, base), texelFetch(u_Transforms, base + 1),
                      texelFetch(u_Transforms, base + 2), texelFetch(u_Transforms, base + 3));
    vec4 p = world * vec4(a_Position, 1.0);
    v_World = p.xyz;
    gl_Position = u_LightViewProjection * p;
}
