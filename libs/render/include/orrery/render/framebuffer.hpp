#pragma once
// Off-screen render targets: a framebuffer with colour texture attachments (sampled by later
// passes) and an optional depth buffer. The renderer draws linear HDR colour into an RGBA16F
// RenderTarget; postfx and the resolve pass read its colour textures.

#include <string>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/render/gl_object.hpp>
#include <orrery/render/image.hpp>

namespace orrery::render {

/// Colour attachment formats.
enum class ColorFormat {
    Rgba8,       ///< GL_RGBA8, 8-bit unsigned normalised
    Srgb8Alpha8, ///< GL_SRGB8_ALPHA8, writes are sRGB-encoded when GL_FRAMEBUFFER_SRGB is on
    Rgba16F,     ///< GL_RGBA16F, the HDR scene colour
    Rgba32F,     ///< GL_RGBA32F
    R32Ui,       ///< GL_R32UI, one unsigned integer (object ids); cleared to 0, never filtered
};

struct RenderTargetDesc {
    int width = 0;                                         ///< pixels, >= 1
    int height = 0;                                        ///< pixels, >= 1
    std::vector<ColorFormat> colors{ColorFormat::Rgba16F}; ///< attachment i = GL_COLOR_ATTACHMENTi
    bool depth = true;                                     ///< a 24-bit depth renderbuffer
    bool linear_filter = true; ///< GL_LINEAR sampling of the colour textures (else GL_NEAREST)
    std::string label = "render target";
};

/// A complete framebuffer with its attachments. Move-only.
class RenderTarget {
public:
    RenderTarget() = default;
    /// Creates the framebuffer; every colour attachment is drawn to
    /// (glNamedFramebufferDrawBuffers). Fails when the driver reports the framebuffer incomplete.
    /// Precondition: width, height in [1, GL_MAX_RENDERBUFFER_SIZE], at least one colour
    /// attachment, at most 8.
    [[nodiscard]] static Result<RenderTarget> create(const RenderTargetDesc& desc);

    [[nodiscard]] int width() const noexcept { return width_; }
    [[nodiscard]] int height() const noexcept { return height_; }
    [[nodiscard]] unsigned framebuffer() const noexcept { return framebuffer_.id(); }
    /// Texture name of colour attachment `index` (a GL_TEXTURE_2D, one mip level).
    [[nodiscard]] unsigned color_texture(std::size_t index = 0) const;
    [[nodiscard]] std::size_t color_count() const noexcept { return colors_.size(); }
    [[nodiscard]] ColorFormat color_format(std::size_t index = 0) const;

    /// Binds as GL_FRAMEBUFFER and sets the viewport to the whole target.
    void bind() const;
    /// Clears every colour attachment to `color` (integer attachments to 0) and depth to 1;
    /// with `first_color` false, colour attachment 0 keeps what it holds (the renderer copies
    /// the sky into it).
    void clear(glm::vec4 color = {0, 0, 0, 1}, bool first_color = true) const;

    /// Reads colour attachment `index` as floats (RGBA, rows top to bottom).
    [[nodiscard]] std::vector<glm::vec4> read_float(std::size_t index = 0) const;
    /// Reads colour attachment `index` as 8-bit RGBA (values clamped, no gamma), top row first.
    [[nodiscard]] Image read_rgba8(std::size_t index = 0) const;
    [[nodiscard]] bool has_depth() const noexcept { return static_cast<bool>(depth_); }

private:
    int width_ = 0;
    int height_ = 0;
    GlFramebuffer framebuffer_;
    std::vector<GlTexture> colors_;
    std::vector<ColorFormat> formats_;
    GlRenderbuffer depth_;
};

/// Whether `framebuffer` (not the default one, 0) stores sRGB-encoded colour in its colour
/// attachment 0 (a ColorFormat::Srgb8Alpha8 target): with GL_FRAMEBUFFER_SRGB on, the GL encodes
/// the linear values written there, which the resolve passes then need not do.
[[nodiscard]] bool stores_srgb(unsigned framebuffer);

/// How a pass writing display colour into `destination` encodes it, for the ENCODING of
/// render's resolve.frag and postfx's composite.frag: `shader` 0 the exact sRGB curve, 1 none
/// (a gamma of 1, or the sRGB curve applied by the GL as it writes: `hardware_srgb`, a
/// destination that stores_srgb(), to be drawn with GL_FRAMEBUFFER_SRGB on; llvmpipe's encoding
/// takes 2 ms less at 720p than pow() per pixel), 2 value^(1 / gamma). `gamma` <= 0 asks for the
/// sRGB curve.
struct DisplayEncoding {
    int shader = 0;
    bool hardware_srgb = false;
};
[[nodiscard]] DisplayEncoding display_encoding(float gamma, unsigned destination);

/// Binds the default framebuffer (0) as GL_FRAMEBUFFER with a width x height viewport.
void bind_default_framebuffer(int width, int height);

} // namespace orrery::render
