#include <orrery/render/gl_object.hpp>

#include <glad/gl.h>

#include <algorithm>

namespace orrery::render {

static_assert(BufferTraits::label_kind == GL_BUFFER);
static_assert(VertexArrayTraits::label_kind == GL_VERTEX_ARRAY);
static_assert(TextureTraits::label_kind == GL_TEXTURE);
static_assert(FramebufferTraits::label_kind == GL_FRAMEBUFFER);
static_assert(RenderbufferTraits::label_kind == GL_RENDERBUFFER);
static_assert(ShaderTraits::label_kind == GL_SHADER);
static_assert(ProgramTraits::label_kind == GL_PROGRAM);
static_assert(QueryTraits::label_kind == GL_QUERY);
static_assert(sizeof(GLuint) == sizeof(unsigned));

void detail::label_gl_object(unsigned kind, unsigned id, std::string_view label) noexcept {
    if (glObjectLabel == nullptr) {
        return;
    }
    GLint max_length = 0;
    glGetIntegerv(GL_MAX_LABEL_LENGTH, &max_length);
    const auto length =
        std::min<std::size_t>(label.size(), static_cast<std::size_t>(std::max(max_length - 1, 0)));
    glObjectLabel(kind, id, static_cast<GLsizei>(length), label.data());
}

unsigned BufferTraits::create() {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    return id;
}
void BufferTraits::destroy(unsigned id) noexcept {
    glDeleteBuffers(1, &id);
}

unsigned VertexArrayTraits::create() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    return id;
}
void VertexArrayTraits::destroy(unsigned id) noexcept {
    glDeleteVertexArrays(1, &id);
}

unsigned TextureTraits::create(unsigned target) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    return id;
}
void TextureTraits::destroy(unsigned id) noexcept {
    glDeleteTextures(1, &id);
}

unsigned FramebufferTraits::create() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    return id;
}
void FramebufferTraits::destroy(unsigned id) noexcept {
    glDeleteFramebuffers(1, &id);
}

unsigned RenderbufferTraits::create() {
    GLuint id = 0;
    glCreateRenderbuffers(1, &id);
    return id;
}
void RenderbufferTraits::destroy(unsigned id) noexcept {
    glDeleteRenderbuffers(1, &id);
}

unsigned ShaderTraits::create(unsigned stage) {
    return glCreateShader(stage);
}
void ShaderTraits::destroy(unsigned id) noexcept {
    glDeleteShader(id);
}

unsigned ProgramTraits::create() {
    return glCreateProgram();
}
void ProgramTraits::destroy(unsigned id) noexcept {
    glDeleteProgram(id);
}

unsigned QueryTraits::create(unsigned target) {
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    return id;
}
void QueryTraits::destroy(unsigned id) noexcept {
    glDeleteQueries(1, &id);
}

} // namespace orrery::render
