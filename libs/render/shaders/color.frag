#version 450 core
// One flat colour (the normals view).

uniform vec3 u_Color;
layout(location = 0) out vec4 o_Color;

void main() { o_Color = vec4(u_Color, 1.0); }
