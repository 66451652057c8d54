#pragma once
// Image comparison for the app tests (test code): the same measures as tests/render's golden
// tests, so thresholds mean the same thing across the suite.

#include <algorithm>
#include <cstdlib>

#include <orrery/render/image.hpp>

namespace orrery::app_testing {

struct ImageDiff {
    int max = 0;              ///< largest absolute channel difference (RGB), 0..255
    double mean = 0.0;        ///< mean absolute channel difference over all RGB channels
    double over_16 = 0.0;     ///< fraction of pixels with some channel differing by more than 16
    render::Image difference; ///< |a - b| per channel, amplified x4
};

/// Precondition: same size.
inline ImageDiff compare_images(const render::Image& a, const render::Image& b) {
    ImageDiff diff;
    diff.difference = render::Image(a.width, a.height);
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
    diff.mean = static_cast<double>(sum) / static_cast<double>(pixels * 3);
    diff.over_16 = static_cast<double>(over) / static_cast<double>(pixels);
    return diff;
}

} // namespace orrery::app_testing
