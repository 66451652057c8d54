#version 450 core
// The explode effect: every triangle moves along its own face normal by u_Explode view-space
// units (= world units, the view matrix being rigid). The face normal comes from the triangle's
// edges, not from the vertex normals; the vertex normals still light the fragments.

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec3 v_Position[];
layout(location = 1) in vec3 v_Normal[];
layout(location = 2) in vec2 v_TexCoord[];
layout(location = 3) flat in int v_Object[];
layout(location = 4) flat in vec2 v_Impostor[]; // (0, 0): impostors are never exploded
layout(location = 5) flat in float v_Facing[]; // -1: a mirroring world matrix (the .vert)

layout(location = 0) out vec3 g_Position;
layout(location = 1) out vec3 g_Normal;
layout(location = 2) out vec2 g_TexCoord;
layout(location = 3) flat out int g_Object;
layout(location = 4) flat out vec2 g_Impostor;

uniform mat4 u_Projection;
uniform float u_Explode;

void main() {
    // Counter-clockwise triangles: (b - a) x (c - a) points out of the front face; a mirroring
    // world matrix turns them clockwise, and the cross product inwards (v_Facing -1).
    vec3 face = cross(v_Position[1] - v_Position[0], v_Position[2] - v_Position[0]);
    float len = length(face);
    vec3 offset = len > 0.0 ? face * (v_Facing[0] * u_Explode / len) : vec3(0.0);
    for (int i = 0; i < 3; ++i) {
        g_Position = v_Position[i] + offset;
        g_Normal = v_Normal[i];
        g_TexCoord = v_TexCoord[i];
        g_Object = v_Object[i];
        g_Impostor = v_Impostor[i];
        gl_Position = u_Projection * vec4(g_Position, 1.0);
        EmitVertex();
    }
    EndPrimitive();
}
