#include <orrery/render/texture_array.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <stb_image_resize.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

namespace orrery::render {

Image resize_srgb(const Image& image, int width, int height) {
    if (width < 1 || height < 1 || image.width < 1 || image.height < 1) {
        throw PreconditionError(
            fmt::format("render::resize_srgb(): expected sizes >= 1, got {}x{} -> {}x{}",
                        image.width, image.height, width, height));
    }
    if (image.width == width && image.height == height) {
        return image;
    }
    Image out(width, height);
    stbir_resize_uint8_srgb(image.rgba.data(), image.width, image.height, 0, out.rgba.data(), width,
                            height, 0, 4, 3, 0);
    return out;
}

TextureArray TextureArray::create(int width, int height, int layers, std::string_view label) {
    GLint max_size = 0;
    GLint max_layers = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
    if (width < 1 || height < 1 || width > max_size || height > max_size || layers < 1 ||
        layers > max_layers) {
        throw PreconditionError(fmt::format("render::TextureArray::create(): expected size in [1, "
                                            "{}] and layers in [1, {}], got {}x{}x{}",
                                            max_size, max_layers, width, height, layers));
    }
    TextureArray array;
    array.width_ = width;
    array.height_ = height;
    array.layers_ = layers;
    array.texture_ = GlTexture::create(label, GL_TEXTURE_2D_ARRAY);
    const auto largest = static_cast<unsigned>(std::max(width, height));
    const auto levels = static_cast<int>(std::bit_width(largest));
    glTextureStorage3D(array.texture_.id(), levels, GL_SRGB8_ALPHA8, width, height, layers);
    glTextureParameteri(array.texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(array.texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(array.texture_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(array.texture_.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    return array;
}

void TextureArray::upload(int layer, const Image& image) {
    if (layer < 0 || layer >= layers_) {
        throw PreconditionError(fmt::format(
            "render::TextureArray::upload(): layer {} outside [0, {})", layer, layers_));
    }
    const Image sized = resize_srgb(image, width_, height_);
    // GL's first row is the bottom one.
    const auto row = static_cast<std::size_t>(width_) * 4;
    std::vector<std::uint8_t> flipped(sized.rgba.size());
    for (std::size_t y = 0; y < static_cast<std::size_t>(height_); ++y) {
        std::memcpy(flipped.data() + y * row,
                    sized.rgba.data() + (static_cast<std::size_t>(height_) - 1 - y) * row, row);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage3D(texture_.id(), 0, 0, 0, layer, width_, height_, 1, GL_RGBA,
                        GL_UNSIGNED_BYTE, flipped.data());
    glGenerateTextureMipmap(texture_.id());
}

void TextureArray::bind(unsigned unit) const {
    glBindTextureUnit(unit, texture_.id());
}

} // namespace orrery::render
