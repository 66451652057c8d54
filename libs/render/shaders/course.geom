#version 450 core
// The explode effect for the course look (as mesh.geom): every triangle moves along its own
// face normal by u_Explode eye-space units; the colours lit per vertex go along unchanged.

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

layout(location = 0) in vec3 v_Position[];
layout(location = 1) in vec4 v_Color[];
layout(location = 2) in vec2 v_TexCoord[];
layout(location = 3) flat in float v_Layer[];
layout(location = 4) flat in uint v_Id[];
layout(location = 5) flat in float v_Facing[]; // -1: a mirroring world matrix (the .vert)

layout(location = 1) out vec4 g_Color;
layout(location = 2) out vec2 g_TexCoord;
layout(location = 3) flat out float g_Layer;
layout(location = 4) flat out uint g_Id;

uniform mat4 u_Projection;
uniform float u_Explode;

void main() {
    vec3 face = cross(v_Position[1] - v_Position[0], v_Position[2] - v_Position[0]);
    float len = length(face);
    vec3 offset = len > 0.0 ? face * (v_Facing[0] * u_Explode / len) : vec3(0.0);
    for (int i = 0; i < 3; ++i) {
        g_Color = v_Color[i];
        g_TexCoord = v_TexCoord[i];
        g_Layer = v_Layer[i];
        g_Id = v_Id[i];
        gl_Position = u_Projection * vec4(v_Position[i] + offset, 1.0);
        EmitVertex();
    }
    EndPrimitive();
}
