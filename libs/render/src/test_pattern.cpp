#include <orrery/render/test_pattern.hpp>

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <string>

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

std::string info_log(GLuint object, bool is_program) {
    GLint length = 0;
    if (is_program) {
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    } else {
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    }
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    if (is_program) {
        glGetProgramInfoLog(object, length, nullptr, log.data());
    } else {
        glGetShaderInfoLog(object, length, nullptr, log.data());
    }
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) {
        log.pop_back();
    }
    return log;
}

GLuint compile(GLenum stage, const char* source, std::string& error) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_FALSE) {
        error = info_log(shader, false);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

} // namespace

Status draw_test_pattern(int width, int height) {
    std::string error;
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, error);
    if (vs == 0) {
        return Error{"test_pattern.vert", 0, "shader does not compile: " + error};
    }
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source, error);
    if (fs == 0) {
        glDeleteShader(vs);
        return Error{"test_pattern.frag", 0, "shader does not compile: " + error};
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint linked = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (linked == GL_FALSE) {
        const std::string log = info_log(program, true);
        glDeleteProgram(program);
        return Error{"test_pattern", 0, "program does not link: " + log};
    }

    GLuint vao = 0;
    glGenVertexArrays(1, &vao); // core profile: a draw needs a bound vertex array
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 64.0f / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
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
