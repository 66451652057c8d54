#pragma once
// Image comparison for the golden-image and conformance tests: one metric for the whole suite.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <orrery/render/image.hpp>

namespace orrery::testing {

using render::Image;

struct ImageDiff {
    int max = 0;          ///< largest absolute channel difference (RGB), 0..255
    double mean = 0.0;    ///< mean absolute channel difference over all RGB channels
    double over_16 = 0.0; ///< fraction of pixels with some channel differing by more than 16
    Image difference;     ///< |a - b| per channel, amplified x4, alpha 255
};

/// Compares two images of the same size (precondition).
inline ImageDiff compare_images(const Image& a, const Image& b) {
    ImageDiff diff;
    diff.difference = Image(a.width, a.height);
    long long sum = 0;
    long long over = 0;
    const std::size_t pixels =
        static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    for (std::size_t i = 0; i < pixels; ++i) {
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const int d = std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c]));
            worst = std::max(worst, d);
            sum += d;
            diff.difference.rgba[i * 4 + c] = static_cast<std::uint8_t>(std::min(255, d * 4));
        }
        diff.difference.rgba[i * 4 + 3] = 255;
        diff.max = std::max(diff.max, worst);
        over += worst > 16 ? 1 : 0;
    }
    diff.mean = pixels == 0 ? 0.0 : static_cast<double>(sum) / static_cast<double>(pixels * 3);
    diff.over_16 = pixels == 0 ? 0.0 : static_cast<double>(over) / static_cast<double>(pixels);
    return diff;
}

/// Places images side by side (heights may differ; the gap is black).
inline Image side_by_side(std::initializer_list<const Image*> images) {
    int width = 0;
    int height = 0;
    for (const Image* image : images) {
        width += image->width;
        height = std::max(height, image->height);
    }
    Image out(width, height);
    for (std::size_t i = 3; i < out.rgba.size(); i += 4) {
        out.rgba[i] = 255;
    }
    int x0 = 0;
    for (const Image* image : images) {
        for (int y = 0; y < image->height; ++y) {
            for (int x = 0; x < image->width; ++x) {
                out.set(x0 + x, y, image->at(x, y));
            }
        }
        x0 += image->width;
    }
    return out;
}

/// The rectangle [x, x + w) x [y, y + h) of `image` (precondition: inside).
inline Image crop(const Image& image, int x0, int y0, int w, int h) {
    Image out(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            out.set(x, y, image.at(x0 + x, y0 + y));
        }
    }
    return out;
}

} // namespace orrery::testing
