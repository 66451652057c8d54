#pragma once
// All of a scene's textures in one GL_TEXTURE_2D_ARRAY of GL_SRGB8_ALPHA8 layers (sampled as
// linear colour, mipmapped, trilinear, repeat wrapping), so one sampler serves every material.

#include <string_view>
#include <vector>

#include <orrery/geometry/result.hpp>
#include <orrery/render/gl_object.hpp>
#include <orrery/render/image.hpp>

namespace orrery::render {

/// Resizes `image` to width x height with sRGB-correct filtering (stbir_resize_uint8_srgb; alpha
/// linear). Returns a copy when the size already matches. Precondition: sizes >= 1.
[[nodiscard]] Image resize_srgb(const Image& image, int width, int height);

class TextureArray {
public:
    TextureArray() = default;
    /// Allocates `layers` layers of width x height with a full mip chain. Precondition: sizes in
    /// [1, GL_MAX_TEXTURE_SIZE], layers in [1, GL_MAX_ARRAY_TEXTURE_LAYERS].
    [[nodiscard]] static TextureArray create(int width, int height, int layers,
                                             std::string_view label = "texture array");

    /// Uploads `image` (resized to the array's size when it differs) into `layer` and rebuilds
    /// the mipmaps. Image rows are top to bottom; the upload flips them so UV (0,0) is the
    /// image's bottom-left corner, as in the course's model files.
    void upload(int layer, const Image& image);

    /// Binds the array to texture unit `unit`.
    void bind(unsigned unit) const;

    [[nodiscard]] int width() const noexcept { return width_; }
    [[nodiscard]] int height() const noexcept { return height_; }
    [[nodiscard]] int layers() const noexcept { return layers_; }
    [[nodiscard]] unsigned id() const noexcept { return texture_.id(); }

private:
    GlTexture texture_;
    int width_ = 0;
    int height_ = 0;
    int layers_ = 0;
};

} // namespace orrery::render
