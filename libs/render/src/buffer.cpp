#include <orrery/render/buffer.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <string>

#include <orrery/geometry/result.hpp>

namespace orrery::render {

Buffer Buffer::create(std::string_view label) {
    Buffer buffer;
    buffer.buffer_ = GlBuffer::create(label);
    return buffer;
}

void Buffer::set_data(std::span<const std::byte> bytes, bool dynamic) {
    glNamedBufferData(buffer_.id(), static_cast<GLsizeiptr>(bytes.size()), bytes.data(),
                      dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
    capacity_ = bytes.size();
}

void Buffer::write(std::span<const std::byte> bytes, std::size_t offset) {
    const std::size_t needed = offset + bytes.size();
    if (needed > capacity_) {
        std::size_t capacity = capacity_ == 0 ? 256 : capacity_;
        while (capacity < needed) {
            capacity *= 2;
        }
        glNamedBufferData(buffer_.id(), static_cast<GLsizeiptr>(capacity), nullptr,
                          GL_DYNAMIC_DRAW);
        capacity_ = capacity;
    }
    if (!bytes.empty()) {
        glNamedBufferSubData(buffer_.id(), static_cast<GLintptr>(offset),
                             static_cast<GLsizeiptr>(bytes.size()), bytes.data());
    }
}

void Buffer::bind_uniform(unsigned index) const {
    glBindBufferBase(GL_UNIFORM_BUFFER, index, buffer_.id());
}
void Buffer::bind_storage(unsigned index) const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, buffer_.id());
}

TextureBuffer TextureBuffer::create(std::string_view label) {
    TextureBuffer buffer;
    buffer.buffer_ = GlBuffer::create(std::string(label) + " (storage)");
    buffer.texture_ = GlTexture::create(label, GL_TEXTURE_BUFFER);
    return buffer;
}

void TextureBuffer::update(std::span<const glm::vec4> texels) {
    const std::size_t bytes = texels.size_bytes();
    if (bytes > capacity_ || capacity_ == 0) {
        GLint max_texels = 0;
        glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
        if (texels.size() > static_cast<std::size_t>(max_texels)) {
            throw PreconditionError(fmt::format("render::TextureBuffer::update(): {} texels exceed "
                                                "GL_MAX_TEXTURE_BUFFER_SIZE = {}",
                                                texels.size(), max_texels));
        }
        std::size_t capacity = capacity_ == 0 ? 1024 : capacity_;
        while (capacity < bytes) {
            capacity *= 2;
        }
        capacity = std::min(capacity, static_cast<std::size_t>(max_texels) * 16);
        glNamedBufferData(buffer_.id(), static_cast<GLsizeiptr>(capacity), nullptr,
                          GL_DYNAMIC_DRAW);
        capacity_ = capacity;
        // Re-attach: the texture sees the buffer's new storage.
        glTextureBuffer(texture_.id(), GL_RGBA32F, buffer_.id());
    }
    if (bytes > 0) {
        glNamedBufferSubData(buffer_.id(), 0, static_cast<GLsizeiptr>(bytes), texels.data());
    }
}

void TextureBuffer::bind(unsigned unit) const {
    glBindTextureUnit(unit, texture_.id());
}

} // namespace orrery::render
