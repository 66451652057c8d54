#version 450 core
// The normals view: one line per vertex, from the vertex along its normal, u_Length long.

layout(points) in;
layout(line_strip, max_vertices = 2) out;

layout(location = 0) in vec3 v_Position[];
layout(location = 1) in vec3 v_Normal[];

uniform mat4 u_Projection;
uniform float u_Length;

void main() {
    gl_Position = u_Projection * vec4(v_Position[0], 1.0);
    EmitVertex();
    gl_Position = u_Projection * vec4(v_Position[0] + v_Normal[0] * u_Length, 1.0);
    EmitVertex();
    EndPrimitive();
}
