#include "texture_set.hpp"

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
    const char* kind = raw ? "raw " : "";
    if (sources_.empty()) {
        Image white(1, 1);
        white.set(0, 0, {255, 255, 255, 255});
        v.arrays.push_back(
            TextureArray::create(1, 1, 1, fmt::format("scene textures {}1x1", kind), encoding));
        v.arrays.back().upload_chain(0, std::span(&white, 1));
        return;
    }
    // Groups in order of first appearance, so the layout does not depend on sizes' order. Both
    // encodings lay out the same groups.
    std::map<std::pair<int, int>, int> group_of_size;
    group_sizes_.clear();
    group_layers_.clear();
    slots_.assign(sources_.size(), {});
    for (std::size_t i = 0; i < sources_.size(); ++i) {
        const auto size = kept_size(sources_[i].width, sources_[i].height, max_side_);
        const auto [it, added] =
            group_of_size.try_emplace(size, static_cast<int>(group_sizes_.size()));
        if (added) {
            group_sizes_.push_back(size);
            group_layers_.push_back(0);
        }
        slots_[i] = {it->second, group_layers_[static_cast<std::size_t>(it->second)]++};
    }
    // Resize and mip chains on every core; the GL uploads below stay on this thread.
    std::vector<std::vector<Image>> chains(sources_.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next++; i < sources_.size(); i = next++) {
            const auto [w, h] = group_sizes_[static_cast<std::size_t>(slots_[i].group)];
            chains[i] = raw ? mip_chain_raw(resize_raw(sources_[i], w, h))
                            : mip_chain_srgb(resize_srgb(sources_[i], w, h));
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
    for (std::size_t g = 0; g < group_sizes_.size(); ++g) {
        const auto [w, h] = group_sizes_[g];
        v.arrays.push_back(TextureArray::create(
            w, h, group_layers_[g], fmt::format("scene textures {}{}x{}", kind, w, h), encoding));
    }
    for (std::size_t i = 0; i < sources_.size(); ++i) {
        v.arrays[static_cast<std::size_t>(slots_[i].group)].upload_chain(slots_[i].layer,
                                                                         chains[i]);
    }
}

} // namespace orrery::render::detail
