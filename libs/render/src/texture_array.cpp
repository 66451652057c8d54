#include <orrery/render/texture_array.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <stb_image_resize.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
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

Image resize_raw(const Image& image, int width, int height) {
    if (width < 1 || height < 1 || image.width < 1 || image.height < 1) {
        throw PreconditionError(
            fmt::format("render::resize_raw(): expected sizes >= 1, got {}x{} -> {}x{}",
                        image.width, image.height, width, height));
    }
    if (image.width == width && image.height == height) {
        return image;
    }
    Image out(width, height);
    stbir_resize_uint8(image.rgba.data(), image.width, image.height, 0, out.rgba.data(), width,
                       height, 0, 4);
    return out;
}

namespace {

// sRGB <-> linear through tables: 8-bit sRGB to 16-bit linear, and 16-bit linear back to 8-bit
// sRGB (the 16-bit step keeps the darkest sRGB codes apart: their linear spacing is ~1/3300).
struct SrgbTables {
    std::array<std::uint16_t, 256> to_linear{};
    std::array<std::uint8_t, 65536> to_srgb{};
    SrgbTables() {
        for (int i = 0; i < 256; ++i) {
            const double c = i / 255.0;
            const double l = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
            to_linear[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(l * 65535.0 + 0.5);
        }
        for (int i = 0; i < 65536; ++i) {
            const double l = i / 65535.0;
            const double c = l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
            to_srgb[static_cast<std::size_t>(i)] =
                static_cast<std::uint8_t>(std::clamp(c * 255.0 + 0.5, 0.0, 255.0));
        }
    }
};

const SrgbTables& srgb_tables() {
    static const SrgbTables tables;
    return tables;
}

Image half_srgb(const Image& src) {
    const SrgbTables& t = srgb_tables();
    const int w = std::max(1, src.width / 2);
    const int h = std::max(1, src.height / 2);
    Image out(w, h);
    const auto row = static_cast<std::size_t>(src.width) * 4;
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* r0 = src.rgba.data() + static_cast<std::size_t>(2 * y) * row;
        const std::uint8_t* r1 =
            src.rgba.data() + static_cast<std::size_t>(std::min(2 * y + 1, src.height - 1)) * row;
        std::uint8_t* o =
            out.rgba.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 4;
        for (int x = 0; x < w; ++x) {
            const std::size_t a = static_cast<std::size_t>(2 * x) * 4;
            const std::size_t b = static_cast<std::size_t>(std::min(2 * x + 1, src.width - 1)) * 4;
            for (std::size_t c = 0; c < 3; ++c) {
                const auto sum =
                    static_cast<unsigned>(t.to_linear[r0[a + c]] + t.to_linear[r0[b + c]] +
                                          t.to_linear[r1[a + c]] + t.to_linear[r1[b + c]]);
                o[static_cast<std::size_t>(x) * 4 + c] = t.to_srgb[(sum + 2) / 4];
            }
            o[static_cast<std::size_t>(x) * 4 + 3] =
                static_cast<std::uint8_t>((r0[a + 3] + r0[b + 3] + r1[a + 3] + r1[b + 3] + 2) / 4);
        }
    }
    return out;
}

std::vector<Image> mip_chain(Image level0, const char* name, Image (*half)(const Image&)) {
    if (level0.width < 1 || level0.height < 1) {
        throw PreconditionError(fmt::format("render::{}(): expected a non-empty image, got {}x{}",
                                            name, level0.width, level0.height));
    }
    const int levels = mip_level_count(level0.width, level0.height);
    std::vector<Image> chain;
    chain.reserve(static_cast<std::size_t>(levels));
    chain.push_back(std::move(level0));
    for (int i = 1; i < levels; ++i) {
        chain.push_back(half(chain.back()));
    }
    return chain;
}

} // namespace

int mip_level_count(int width, int height) noexcept {
    return static_cast<int>(std::bit_width(static_cast<unsigned>(std::max({width, height, 1}))));
}

std::vector<Image> mip_chain_srgb(Image level0) {
    return mip_chain(std::move(level0), "mip_chain_srgb", half_srgb);
}

TextureArray TextureArray::create(int width, int height, int layers, std::string_view label,
                                  TexelEncoding encoding) {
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
    array.encoding_ = encoding;
    const bool raw = encoding == TexelEncoding::Raw;
    array.levels_ = raw ? 1 : mip_level_count(width, height);
    array.texture_ = GlTexture::create(label, GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(array.texture_.id(), array.levels_, raw ? GL_RGBA8 : GL_SRGB8_ALPHA8, width,
                       height, layers);
    glTextureParameteri(array.texture_.id(), GL_TEXTURE_MIN_FILTER,
                        raw ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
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
    const Image sized = encoding_ == TexelEncoding::Raw ? resize_raw(image, width_, height_)
                                                        : resize_srgb(image, width_, height_);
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
    if (levels_ > 1) {
        glGenerateTextureMipmap(texture_.id());
    }
}

void TextureArray::upload_chain(int layer, std::span<const Image> chain) {
    if (layer < 0 || layer >= layers_) {
        throw PreconditionError(fmt::format(
            "render::TextureArray::upload_chain(): layer {} outside [0, {})", layer, layers_));
    }
    if (static_cast<int>(chain.size()) != levels_) {
        throw PreconditionError(
            fmt::format("render::TextureArray::upload_chain(): expected {} levels, got {}", levels_,
                        chain.size()));
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> flipped;
    for (std::size_t level = 0; level < chain.size(); ++level) {
        const Image& image = chain[level];
        const int w = std::max(1, width_ >> level);
        const int h = std::max(1, height_ >> level);
        if (image.width != w || image.height != h) {
            throw PreconditionError(fmt::format(
                "render::TextureArray::upload_chain(): level {} is {}x{}, expected {}x{}", level,
                image.width, image.height, w, h));
        }
        const auto row = static_cast<std::size_t>(w) * 4;
        flipped.resize(image.rgba.size());
        for (std::size_t y = 0; y < static_cast<std::size_t>(h); ++y) {
            std::memcpy(flipped.data() + y * row,
                        image.rgba.data() + (static_cast<std::size_t>(h) - 1 - y) * row, row);
        }
        glTextureSubImage3D(texture_.id(), static_cast<GLint>(level), 0, 0, layer, w, h, 1, GL_RGBA,
                            GL_UNSIGNED_BYTE, flipped.data());
    }
}

void TextureArray::bind(unsigned unit) const {
    glBindTextureUnit(unit, texture_.id());
}

} // namespace orrery::render
