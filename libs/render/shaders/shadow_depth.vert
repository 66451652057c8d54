#version 450 core
// The shadow pass: mesh vertices into a light's clip space. The world matrices arrive as the same
// per-instance attributes as mesh.vert's (locations 3-6, divisor 1, base instance = the run's
// first slot).

layout(location = 0) in vec3 a_Position;
layout(location = 2) in vec2 a_TexCoord;
layout(location = 3) in mat4 a_World;

uniform mat4 u_LightViewProjection; // world -> the light's clip space
// Sphere impostors (as mesh.vert): one point as wide as the volume sphere, at least a texel.
layout(location = 20) uniform int u_Impostor;
uniform float u_PointScale; // the map's texels per clip-space unit

layout(location = 0) out vec3 v_World;
layout(location = 1) flat out float v_Ratio; // impostors: the point's size over the diameter

void main() {
    vec4 p = a_World * vec4(a_Position, 1.0);
    v_World = p.xyz;
    gl_Position = u_LightViewProjection * p;
    v_Ratio = 1.0;
    if (u_Impostor != 0) {
        float radius = a_TexCoord.x * pow(abs(determinant(mat3(a_World))), 1.0 / 3.0);
        float diameter = max(2.0 * radius * u_PointScale / gl_Position.w, 1e-6);
        gl_PointSize = max(diameter, 1.0);
        v_Ratio = gl_PointSize / diameter;
    }
}
