#include <orrery/render/debug_output.hpp>

#include <glad/gl.h>

#include <cstdio>
#include <mutex>
#include <string_view>

#include <fmt/format.h>

namespace orrery::render {

namespace {

struct ErrorLog {
    std::mutex mutex;
    std::vector<std::string> messages;
};

ErrorLog& error_log() {
    static ErrorLog log;
    return log;
}

std::string_view source_name(GLenum source) {
    switch (source) {
    case GL_DEBUG_SOURCE_API:
        return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
        return "window system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER:
        return "shader compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY:
        return "third party";
    case GL_DEBUG_SOURCE_APPLICATION:
        return "application";
    default:
        return "other";
    }
}

void GLAPIENTRY on_debug_message(GLenum source, GLenum type, GLuint id, GLenum /*severity*/,
                                 GLsizei length, const GLchar* message, const void* /*user*/) {
    if (type != GL_DEBUG_TYPE_ERROR && type != GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR) {
        return;
    }
    const std::string_view text =
        length >= 0 ? std::string_view(message, std::size_t(length)) : std::string_view(message);
    std::string line = fmt::format("{} (source {}, id {})", text, source_name(source), id);
    std::fprintf(stderr, "render: GL error: %s\n", line.c_str());
    ErrorLog& log = error_log();
    const std::lock_guard lock(log.mutex);
    log.messages.push_back(std::move(line));
}

} // namespace

bool gl_debug_default() noexcept {
    return ORRERY_GL_DEBUG_DEFAULT != 0;
}

void enable_gl_debug_output() {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, nullptr);
    // Only errors reach the callback at all: notifications and performance hints stay inside the
    // driver (llvmpipe sends a shader-recompile note on most first draws).
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR, GL_DONT_CARE, 0, nullptr,
                          GL_TRUE);
    // A shader that does not compile is already a bad-input Error with file:line
    // (Program::compile() reads the info log); the driver's copy of that log is not a GL error.
    glDebugMessageControl(GL_DEBUG_SOURCE_SHADER_COMPILER, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr,
                          GL_FALSE);
}

std::vector<std::string> take_gl_errors() {
    ErrorLog& log = error_log();
    const std::lock_guard lock(log.mutex);
    std::vector<std::string> out;
    out.swap(log.messages);
    return out;
}

} // namespace orrery::render
