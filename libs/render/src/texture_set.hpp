#pragma once
// The renderer's textures: the images as given, grouped by the size they keep (an image keeps its
// own size up to RendererOptions::texture_size a side), one TextureArray per size. Resizing and
// the CPU mip chains run in parallel, once, when the arrays are (re)built. The sRGB arrays are
// built for every frame; the raw ones (TexelEncoding::Raw, the course look's: each image at its
// own size up to GL_MAX_TEXTURE_SIZE, level 0 only) only when a frame asks for them.

#include <vector>

#include <orrery/render/image.hpp>
#include <orrery/render/texture_array.hpp>

namespace orrery::render::detail {

/// Where a texture lives: which group's array, which layer of it.
struct TextureSlot {
    int group = 0;
    int layer = 0;
};

class TextureSet {
public:
    explicit TextureSet(int max_side = 1024) : max_side_(max_side) {}

    /// Adds a copy of `image` (kept until the set is rebuilt); returns its index 0, 1, 2, ...
    int add(const Image& image);
    [[nodiscard]] int size() const noexcept { return static_cast<int>(sources_.size()); }

    /// Makes the arrays of `encoding` when images were added since they were last made (else
    /// does nothing). Each encoding has its own slots (the course look's keep larger sizes).
    void build(TexelEncoding encoding = TexelEncoding::Srgb);

    /// Precondition: build(encoding) was called since the last add().
    [[nodiscard]] const TextureSlot& slot(int texture,
                                          TexelEncoding encoding = TexelEncoding::Srgb) const {
        return variant(encoding).slots[static_cast<std::size_t>(texture)];
    }
    /// Group count (>= 1 after build(): an empty set has one 1x1 white layer).
    [[nodiscard]] int group_count(TexelEncoding encoding = TexelEncoding::Srgb) const noexcept {
        return static_cast<int>(variant(encoding).arrays.size());
    }
    /// Precondition: build(encoding) was called since the last add().
    [[nodiscard]] const TextureArray& array(int group,
                                            TexelEncoding encoding = TexelEncoding::Srgb) const {
        return variant(encoding).arrays[static_cast<std::size_t>(group)];
    }

    /// The size `image` keeps: its own, scaled down (aspect kept, each side >= 1) so that neither
    /// side exceeds max_side.
    [[nodiscard]] static std::pair<int, int> kept_size(int width, int height, int max_side);

private:
    struct Variant {
        bool dirty = true;
        std::vector<TextureSlot> slots;
        std::vector<TextureArray> arrays;
    };
    [[nodiscard]] const Variant& variant(TexelEncoding encoding) const {
        return encoding == TexelEncoding::Raw ? raw_ : srgb_;
    }

    int max_side_;
    std::vector<Image> sources_;
    Variant srgb_;
    Variant raw_;
};

} // namespace orrery::render::detail
