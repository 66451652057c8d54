#include <orrery/postfx/formulas.hpp>

#include <algorithm>
#include <cmath>

namespace orrery::postfx {

float luminance(glm::vec3 rgb) noexcept {
    return 0.2126f * rgb.r + 0.7152f * rgb.g + 0.0722f * rgb.b;
}

float bright_weight(float l, float threshold, float knee) noexcept {
    if (knee <= 0.0f) {
        return l > threshold ? 1.0f : 0.0f;
    }
    const float x = std::clamp((l - threshold + knee) / (2.0f * knee), 0.0f, 1.0f);
    return x <= 0.5f ? 2.0f * x * x : 1.0f - 2.0f * (1.0f - x) * (1.0f - x);
}

glm::vec3 bright_pass(glm::vec3 rgb, float threshold, float knee) noexcept {
    return rgb * bright_weight(luminance(rgb), threshold, knee);
}

namespace {

float tone_map_channel(float x, ToneMapper mapper) noexcept {
    switch (mapper) {
    case ToneMapper::None:
        return x;
    case ToneMapper::Exposure:
        return 1.0f - std::exp(-x);
    case ToneMapper::Reinhard:
        return x / (1.0f + x);
    case ToneMapper::Aces:
        return std::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f,
                          1.0f);
    }
    return x;
}

} // namespace

glm::vec3 tone_map(glm::vec3 rgb, ToneMapper mapper, float exposure) noexcept {
    const glm::vec3 x = rgb * exposure;
    return {tone_map_channel(x.r, mapper), tone_map_channel(x.g, mapper),
            tone_map_channel(x.b, mapper)};
}

glm::vec3 encode_gamma(glm::vec3 rgb, float gamma) noexcept {
    if (gamma == 0.0f) {
        const auto srgb = [](float v) {
            v = std::clamp(v, 0.0f, 1.0f);
            return v < 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
        };
        return {srgb(rgb.r), srgb(rgb.g), srgb(rgb.b)};
    }
    const float inverse = 1.0f / gamma;
    const auto encode = [inverse](float v) { return std::pow(std::max(v, 0.0f), inverse); };
    return {encode(rgb.r), encode(rgb.g), encode(rgb.b)};
}

LinearTaps linear_taps() noexcept {
    const auto& w = gaussian_weights;
    LinearTaps taps{};
    taps.weights = {w[0], w[1] + w[2], w[3] + w[4]};
    taps.offsets = {0.0f, (1.0f * w[1] + 2.0f * w[2]) / (w[1] + w[2]),
                    (3.0f * w[3] + 4.0f * w[4]) / (w[3] + w[4])};
    return taps;
}

} // namespace orrery::postfx
