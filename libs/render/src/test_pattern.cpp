#include <orrery/render/test_pattern.hpp>

#include <orrery/render/gl_object.hpp>
#include <orrery/render/shader.hpp>

#include <glad/gl.h>

#include <algorithm>
#include <cmath>

namespace orrery::render {

namespace {

constexpr const char* vertex_source = R"(#version 330 core
// Corners from gl_VertexID: bottom-left, top-right, top-left (counter-clockwise).
const vec2 corners[3] = vec2[3](vec2(-1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));
void main() { gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0); }
)";

constexpr const char* fragment_source = R"(#version 330 core
out vec4 color;
// gl_FragCoord is the pixel centre (x + 0.5, y + 0.5): 4 * (x + 0.5) = 4x + 2, exact in UNORM8.
void main() { color = vec4(gl_FragCoord.xy * 4.0 / 255.0, 1.0, 1.0); }
)";

} // namespace

Status draw_test_pattern(int width, int height) {
    const ShaderSource stages[] = {{"test_pattern.vert", vertex_source},
                                   {"test_pattern.frag", fragment_source}};
    auto program = Program::from_sources(stages, {}, "test_pattern");
    if (!program) {
        return program.error();
    }
    // Core profile: a draw needs a bound vertex array, even one without attributes.
    const auto vertex_array = GlVertexArray::create("test_pattern");
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 64.0f / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    program->use();
    glBindVertexArray(vertex_array.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    return Ok{};
}

ExpectedPixel expected_test_pattern(int width, int height, int x, int y) {
    const int gl_y = height - 1 - y;
    // The edge runs from (0,0) to (width,height); compare pixel centres in normalised units.
    const double u = (x + 0.5) / width;
    const double v = (gl_y + 0.5) / height;
    const double margin = 1.5 / std::min(width, height);
    if (std::abs(u - v) < margin) {
        return {};
    }
    if (v > u) {
        const auto r = std::min(4 * x + 2, 255);
        const auto g = std::min(4 * gl_y + 2, 255);
        return {true, {static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), 255, 255}};
    }
    return {true, {0, 0, 64, 255}};
}

} // namespace orrery::render
