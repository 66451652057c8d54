#pragma once
// Textures of one size in one GL_TEXTURE_2D_ARRAY of GL_SRGB8_ALPHA8 layers (sampled as linear
// colour; or GL_RGBA8, sampled raw, for the course look; mipmapped, trilinear, repeat wrapping), so
// one sampler serves every material drawn with it. The mip chain is made on the CPU
// (mip_chain_srgb(): a few milliseconds for a 512 x 256 image, where llvmpipe's
// glGenerateTextureMipmap regenerates every layer of the array at each call).

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <orrery/geometry/result.hpp>
#include <orrery/render/gl_object.hpp>
#include <orrery/render/image.hpp>

namespace orrery::render {

/// How an array stores and samples its texels. Srgb: GL_SRGB8_ALPHA8 with a full mip chain,
/// sampled as linear colour, trilinear (the modern look). Raw: GL_RGBA8, level 0 only, sampled
/// with GL_LINEAR (no mipmaps): the file's values, filtered as they are, as the course's
/// fixed-function engine sampled them (the course look; docs/CONFORMANCE.md, note (e)).
enum class TexelEncoding : std::uint8_t { Srgb, Raw };

/// Resizes `image` to width x height with sRGB-correct filtering (stbir_resize_uint8_srgb; alpha
/// linear). Returns a copy when the size already matches. Precondition: sizes >= 1.
[[nodiscard]] Image resize_srgb(const Image& image, int width, int height);

/// As resize_srgb(), filtering the stored values as they are (stbir_resize_uint8).
[[nodiscard]] Image resize_raw(const Image& image, int width, int height);

/// The number of mip levels of a full chain for width x height: bit_width(max(width, height)).
[[nodiscard]] int mip_level_count(int width, int height) noexcept;

/// The full mip chain of `level0`: element i is level i, max(1, w >> i) x max(1, h >> i); each
/// pixel averages the 2 x 2 pixels above it (at an odd edge the last row or column counts for
/// the missing one) in linear light (sRGB decoded, averaged, encoded; alpha averaged as is).
/// Rows top to bottom, as `level0`. Precondition: a non-empty image.
[[nodiscard]] std::vector<Image> mip_chain_srgb(Image level0);

class TextureArray {
public:
    TextureArray() = default;
    /// Allocates `layers` layers of width x height with a full mip chain (Srgb) or level 0 alone
    /// (Raw). Precondition: sizes in [1, GL_MAX_TEXTURE_SIZE], layers in
    /// [1, GL_MAX_ARRAY_TEXTURE_LAYERS].
    [[nodiscard]] static TextureArray create(int width, int height, int layers,
                                             std::string_view label = "texture array",
                                             TexelEncoding encoding = TexelEncoding::Srgb);

    /// Uploads `image` (resized to the array's size when it differs) into `layer` and, for Srgb,
    /// rebuilds the mipmaps of the whole array with glGenerateTextureMipmap (slow under llvmpipe:
    /// use upload_chain() for many layers). Image rows are top to bottom; the upload flips them so
    /// UV (0,0) is the image's bottom-left corner, as in the course's model files.
    void upload(int layer, const Image& image);

    /// Uploads a mip chain made by mip_chain_srgb() into `layer` (for a Raw array: level 0
    /// alone), flipped as upload() does. Precondition: chain[i] is the size of the array's level
    /// i, for every level (levels()).
    void upload_chain(int layer, std::span<const Image> chain);

    /// Binds the array to texture unit `unit`.
    void bind(unsigned unit) const;

    [[nodiscard]] int width() const noexcept { return width_; }
    [[nodiscard]] int height() const noexcept { return height_; }
    [[nodiscard]] int layers() const noexcept { return layers_; }
    [[nodiscard]] unsigned id() const noexcept { return texture_.id(); }
    [[nodiscard]] TexelEncoding encoding() const noexcept { return encoding_; }
    [[nodiscard]] int levels() const noexcept { return levels_; }

private:
    GlTexture texture_;
    int width_ = 0;
    int height_ = 0;
    int layers_ = 0;
    int levels_ = 0;
    TexelEncoding encoding_ = TexelEncoding::Srgb;
};

} // namespace orrery::render
