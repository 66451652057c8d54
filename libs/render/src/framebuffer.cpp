#include <orrery/render/framebuffer.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace orrery::render {

namespace {

GLenum internal_format(ColorFormat format) {
    switch (format) {
    case ColorFormat::Rgba8:
        return GL_RGBA8;
    case ColorFormat::Srgb8Alpha8:
        return GL_SRGB8_ALPHA8;
    case ColorFormat::Rgba16F:
        return GL_RGBA16F;
    case ColorFormat::Rgba32F:
        return GL_RGBA32F;
    case ColorFormat::R32Ui:
        return GL_R32UI;
    }
    return GL_RGBA8;
}

std::string status_name(GLenum status) {
    switch (status) {
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED:
        return "GL_FRAMEBUFFER_UNSUPPORTED";
    default:
        return fmt::format("status {}", status);
    }
}

} // namespace

Result<RenderTarget> RenderTarget::create(const RenderTargetDesc& desc) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (desc.width < 1 || desc.height < 1 || desc.width > max_size || desc.height > max_size) {
        throw PreconditionError(
            fmt::format("render::RenderTarget::create(): expected a size in [1, {}], got {}x{}",
                        max_size, desc.width, desc.height));
    }
    if (desc.colors.empty() || desc.colors.size() > 8) {
        throw PreconditionError(fmt::format(
            "render::RenderTarget::create(): expected 1 to 8 colour attachments, got {}",
            desc.colors.size()));
    }
    // Errors left from before are not this target's: cleared, so that GL_OUT_OF_MEMORY below is.
    while (glGetError() != GL_NO_ERROR) {
    }
    // A target too large for the memory the driver may allocate: GL_OUT_OF_MEMORY from the storage
    // calls, which would otherwise surface as an incomplete framebuffer.
    const auto out_of_memory = [&](const char* what, double bytes_per_pixel) {
        return Error{"", 0,
                     fmt::format("{}: out of memory for its {}x{} {} ({:.0f} MiB)", desc.label,
                                 desc.width, desc.height, what,
                                 static_cast<double>(desc.width) * desc.height * bytes_per_pixel /
                                     (1U << 20))};
    };
    RenderTarget target;
    target.width_ = desc.width;
    target.height_ = desc.height;
    target.formats_ = desc.colors;
    target.framebuffer_ = GlFramebuffer::create(desc.label);
    std::vector<GLenum> draw_buffers;
    for (std::size_t i = 0; i < desc.colors.size(); ++i) {
        GlTexture texture =
            GlTexture::create(fmt::format("{} colour {}", desc.label, i), GL_TEXTURE_2D);
        glTextureStorage2D(texture.id(), 1, internal_format(desc.colors[i]), desc.width,
                           desc.height);
        if (glGetError() == GL_OUT_OF_MEMORY) {
            const ColorFormat f = desc.colors[i];
            return out_of_memory("colour buffer", f == ColorFormat::Rgba32F   ? 16.0
                                                  : f == ColorFormat::Rgba16F ? 8.0
                                                                              : 4.0);
        }
        // Integer textures cannot be filtered.
        const GLint filter =
            desc.linear_filter && desc.colors[i] != ColorFormat::R32Ui ? GL_LINEAR : GL_NEAREST;
        glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, filter);
        glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, filter);
        glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        const auto attachment = static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i);
        glNamedFramebufferTexture(target.framebuffer_.id(), attachment, texture.id(), 0);
        draw_buffers.push_back(attachment);
        target.colors_.push_back(std::move(texture));
    }
    glNamedFramebufferDrawBuffers(target.framebuffer_.id(),
                                  static_cast<GLsizei>(draw_buffers.size()), draw_buffers.data());
    if (desc.depth) {
        target.depth_ = GlRenderbuffer::create(desc.label + " depth");
        glNamedRenderbufferStorage(target.depth_.id(), GL_DEPTH_COMPONENT24, desc.width,
                                   desc.height);
        if (glGetError() == GL_OUT_OF_MEMORY) {
            return out_of_memory("depth buffer", 4.0);
        }
        glNamedFramebufferRenderbuffer(target.framebuffer_.id(), GL_DEPTH_ATTACHMENT,
                                       GL_RENDERBUFFER, target.depth_.id());
    }
    const GLenum status = glCheckNamedFramebufferStatus(target.framebuffer_.id(), GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        return Error{
            "", 0, fmt::format("{}: framebuffer incomplete ({})", desc.label, status_name(status))};
    }
    return target;
}

unsigned RenderTarget::color_texture(std::size_t index) const {
    if (index >= colors_.size()) {
        throw PreconditionError(fmt::format("render::RenderTarget::color_texture(): index {} >= {}",
                                            index, colors_.size()));
    }
    return colors_[index].id();
}

ColorFormat RenderTarget::color_format(std::size_t index) const {
    if (index >= formats_.size()) {
        throw PreconditionError(fmt::format("render::RenderTarget::color_format(): index {} >= {}",
                                            index, formats_.size()));
    }
    return formats_[index];
}

bool stores_srgb(unsigned framebuffer) {
    if (framebuffer == 0) {
        return false;
    }
    GLint encoding = GL_LINEAR;
    glGetNamedFramebufferAttachmentParameteriv(framebuffer, GL_COLOR_ATTACHMENT0,
                                               GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, &encoding);
    return encoding == GL_SRGB;
}

DisplayEncoding display_encoding(float gamma, unsigned destination) {
    if (gamma <= 0.0f) {
        const bool hardware = stores_srgb(destination);
        return {hardware ? 1 : 0, hardware};
    }
    return {gamma == 1.0f ? 1 : 2, false};
}

void RenderTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
}

void RenderTarget::clear(glm::vec4 color, bool first_color) const {
    for (std::size_t i = first_color ? 0 : 1; i < colors_.size(); ++i) {
        if (formats_[i] == ColorFormat::R32Ui) {
            const GLuint zero[4] = {0, 0, 0, 0};
            glClearNamedFramebufferuiv(framebuffer_.id(), GL_COLOR, static_cast<GLint>(i), zero);
        } else {
            glClearNamedFramebufferfv(framebuffer_.id(), GL_COLOR, static_cast<GLint>(i), &color.x);
        }
    }
    if (depth_) {
        const float one = 1.0f;
        glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &one);
    }
}

std::vector<glm::vec4> RenderTarget::read_float(std::size_t index) const {
    const unsigned texture = color_texture(index);
    const auto w = static_cast<std::size_t>(width_);
    const auto h = static_cast<std::size_t>(height_);
    std::vector<glm::vec4> bottom_up(w * h);
    glFinish();
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(bottom_up.size() * 16),
                      bottom_up.data());
    std::vector<glm::vec4> out(w * h);
    for (std::size_t y = 0; y < h; ++y) {
        std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * w), w,
                    out.begin() + static_cast<std::ptrdiff_t>(y * w));
    }
    return out;
}

Image RenderTarget::read_rgba8(std::size_t index) const {
    if (color_format(index) == ColorFormat::Rgba8 ||
        color_format(index) == ColorFormat::Srgb8Alpha8) {
        // The stored bytes as they are (an sRGB texture's encoded bytes: reading a texture
        // decodes nothing), flipped in place: no float copy (at 720p that was 29 MB of fresh
        // pages and 3.7 M lround() calls per frame of a sequence).
        Image image(width_, height_);
        glFinish();
        glGetTextureImage(color_texture(index), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                          static_cast<GLsizei>(image.rgba.size()), image.rgba.data());
        const auto row = static_cast<std::size_t>(width_) * 4;
        std::vector<std::uint8_t> swap(row);
        for (std::size_t top = 0, bottom = static_cast<std::size_t>(height_) - 1; top < bottom;
             ++top, --bottom) {
            std::uint8_t* a = image.rgba.data() + top * row;
            std::uint8_t* b = image.rgba.data() + bottom * row;
            std::memcpy(swap.data(), a, row);
            std::memcpy(a, b, row);
            std::memcpy(b, swap.data(), row);
        }
        return image;
    }
    const std::vector<glm::vec4> pixels = read_float(index);
    Image image(width_, height_);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            const float v = std::clamp(pixels[i][c], 0.0f, 1.0f);
            image.rgba[i * 4 + static_cast<std::size_t>(c)] =
                static_cast<std::uint8_t>(std::lround(v * 255.0f));
        }
    }
    return image;
}

void bind_default_framebuffer(int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
}

} // namespace orrery::render
