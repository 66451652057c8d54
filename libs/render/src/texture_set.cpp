#include "texture_set.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>

#include <fmt/format.h>

namespace orrery::render::detail {

std::pair<int, int> TextureSet::kept_size(int width, int height, int max_side) {
    const int largest = std::max(width, height);
    if (largest <= max_side) {
        return {width, height};
    }
    const double scale = static_cast<double>(max_side) / largest;
    const auto side = [&](int v) {
        return std::clamp(static_cast<int>(std::lround(v * scale)), 1, max_side);
    };
    return {side(width), side(height)};
}

int TextureSet::add(const Image& image) {
    sources_.push_back(image);
    srgb_.dirty = true;
    raw_.dirty = true;
    return static_cast<int>(sources_.size() - 1);
}

void TextureSet::build(TexelEncoding encoding) {
    Variant& v = encoding == TexelEncoding::Raw ? raw_ : srgb_;
    if (!v.dirty) {
        return;
    }
    v.dirty = false;
    v.arrays.clear();
    const bool raw = encoding == TexelEncoding::Raw;
    // The course look's textures keep their own size, as the course's glTexImage2D did (up to
    // what GL can hold); the modern look's are limited to max_side_.
    int max_side = max_side_;
    if (raw) {
        GLint gl_max = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &gl_max);
        max_side = std::max(1, static_cast<int>(gl_max));
    }
    const char* kind = raw ? "raw " : "";
    if (sources_.empty()) {
        Image white(1, 1);
        white.set(0, 0, {255, 255, 255, 255});
        v.arrays.push_back(
            TextureArray::create(1, 1, 1, fmt::format("scene textures {}1x1", kind), encoding));
        v.arrays.back().upload_chain(0, std::span(&white, 1));
        return;
    }
    // Groups in order of first appearance, so the layout does not depend on sizes' order.
    std::map<std::pair<int, int>, int> group_of_size;
    std::vector<std::pair<int, int>> group_sizes;
    std::vector<int> group_layers;
    std::vector<TextureSlot>& slots = v.slots;
    slots.assign(sources_.size(), {});
    for (std::size_t i = 0; i < sources_.size(); ++i) {
        const auto size = kept_size(sources_[i].width, sources_[i].height, max_side);
        const auto [it, added] =
            group_of_size.try_emplace(size, static_cast<int>(group_sizes.size()));
        if (added) {
            group_sizes.push_back(size);
            group_layers.push_back(0);
        }
        slots[i] = {it->second, group_layers[static_cast<std::size_t>(it->second)]++};
    }
    // Resize and mip chains on every core; the GL uploads below stay on this thread.
    std::vector<std::vector<Image>> chains(sources_.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next++; i < sources_.size(); i = next++) {
            const auto [w, h] = group_sizes[static_cast<std::size_t>(slots[i].group)];
            if (raw) {
                chains[i].push_back(resize_raw(sources_[i], w, h)); // level 0 alone
            } else {
                chains[i] = mip_chain_srgb(resize_srgb(sources_[i], w, h));
            }
        }
    };
    const std::size_t threads =
        std::min<std::size_t>(sources_.size(), std::max(1U, std::thread::hardware_concurrency()));
    {
        std::vector<std::jthread> pool;
        for (std::size_t t = 1; t < threads; ++t) {
            pool.emplace_back(work);
        }
        work();
    }
    for (std::size_t g = 0; g < group_sizes.size(); ++g) {
        const auto [w, h] = group_sizes[g];
        v.arrays.push_back(TextureArray::create(
            w, h, group_layers[g], fmt::format("scene textures {}{}x{}", kind, w, h), encoding));
    }
    for (std::size_t i = 0; i < sources_.size(); ++i) {
        v.arrays[static_cast<std::size_t>(slots[i].group)].upload_chain(slots[i].layer, chains[i]);
    }
}

} // namespace orrery::render::detail
