#version 450 core
// One triangle that covers the viewport (no vertex buffer: draw 3 vertices with any VAO bound).
// v_TexCoord runs from (0,0) at the bottom-left to (1,1) at the top-right of the viewport.

layout(location = 0) out vec2 v_TexCoord;

void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_TexCoord = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
