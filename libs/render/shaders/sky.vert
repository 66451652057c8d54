#version 450 core
// The sky: one triangle covering the screen, on the far plane (z = w: window depth 1), so that
// with GL_LEQUAL it shows exactly where no geometry was drawn.

void main() {
    vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(p, 1.0, 1.0);
}
