#version 450 core
// The shadow pass: mesh vertices into a light's clip space. The world matrices arrive as the same
// per-instance attributes as mesh.vert's (locations 3-6, divisor 1, base instance = the run's
// first slot).

layout(location = 0) in vec3 a_Position;
layout(location = 3) in mat4 a_World;

uniform mat4 u_LightViewProjection; // world -> the light's clip space

layout(location = 0) out vec3 v_World;

void main() {
    vec4 p = a_World * vec4(a_Position, 1.0);
    v_World = p.xyz;
    gl_Position = u_LightViewProjection * p;
}
