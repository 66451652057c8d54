#pragma once
// GPU buffers: a plain buffer object, and a texture buffer (a buffer read in shaders through
// texelFetch on a samplerBuffer) for per-object data.

#include <cstddef>
#include <span>
#include <string_view>

#include <glm/vec4.hpp>

#include <orrery/render/gl_object.hpp>

namespace orrery::render {

/// A buffer object with immutable name and growable storage (glNamedBufferData).
class Buffer {
public:
    Buffer() = default;
    /// Creates an empty buffer named `label`.
    [[nodiscard]] static Buffer create(std::string_view label);

    /// Replaces the whole content (reallocates). `dynamic` hints GL_DYNAMIC_DRAW instead of
    /// GL_STATIC_DRAW.
    void set_data(std::span<const std::byte> bytes, bool dynamic = false);
    /// Writes `bytes` at `offset`, growing the storage (doubling) when it is too small; growing
    /// discards the old content beyond what is rewritten.
    void write(std::span<const std::byte> bytes, std::size_t offset = 0);

    [[nodiscard]] unsigned id() const noexcept { return buffer_.id(); }
    /// Bytes of storage allocated.
    [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
    /// glBindBufferBase(GL_UNIFORM_BUFFER, index, id) / GL_SHADER_STORAGE_BUFFER.
    void bind_uniform(unsigned index) const;
    void bind_storage(unsigned index) const;

private:
    GlBuffer buffer_;
    std::size_t capacity_ = 0;
};

/// An RGBA32F texture buffer: an array of vec4 texels read with texelFetch(samplerBuffer, i).
/// Storage grows as needed; update() rewrites the leading texels.
class TextureBuffer {
public:
    TextureBuffer() = default;
    [[nodiscard]] static TextureBuffer create(std::string_view label);

    /// Uploads `texels` to texels [0, texels.size()). Precondition: size below
    /// GL_MAX_TEXTURE_BUFFER_SIZE (at least 65536 texels; 128 Mi with llvmpipe).
    void update(std::span<const glm::vec4> texels);
    /// Binds the texture to texture unit `unit` (glBindTextureUnit).
    void bind(unsigned unit) const;

    [[nodiscard]] unsigned texture_id() const noexcept { return texture_.id(); }
    [[nodiscard]] unsigned buffer_id() const noexcept { return buffer_.id(); }
    [[nodiscard]] std::size_t capacity_texels() const noexcept { return capacity_ / 16; }

private:
    GlBuffer buffer_;
    GlTexture texture_;
    std::size_t capacity_ = 0;
};

/// Views any trivially copyable span as bytes.
template <class T>
[[nodiscard]] std::span<const std::byte> as_bytes(std::span<const T> values) noexcept {
    return std::as_bytes(values);
}

} // namespace orrery::render
