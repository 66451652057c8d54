#include <orrery/render/color.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace orrery::render {

namespace {

float srgb_curve(float encoded) noexcept {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// The curve at the 256 values k / 255 an 8-bit colour (the XML's R, G, B) becomes: looked up,
// not recomputed, when the input is exactly one of them (the stage converts every draw's four
// colours every frame). Same results bit for bit.
struct ByteCurve {
    std::array<float, 256> in{}, out{};
    ByteCurve() noexcept {
        for (int k = 0; k < 256; ++k) {
            in[static_cast<std::size_t>(k)] = static_cast<float>(k) / 255.0f;
            out[static_cast<std::size_t>(k)] = srgb_curve(in[static_cast<std::size_t>(k)]);
        }
    }
};

} // namespace

float srgb_to_linear(float encoded) noexcept {
    static const ByteCurve table;
    const float scaled = encoded * 255.0f;
    if (scaled >= 0.0f && scaled <= 255.0f) {
        const auto k = static_cast<std::size_t>(scaled + 0.5f);
        if (table.in[k] == encoded) {
            return table.out[k];
        }
    }
    return srgb_curve(encoded);
}

float linear_to_srgb(float linear) noexcept {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return c < 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 srgb_to_linear(glm::vec3 encoded) noexcept {
    return {srgb_to_linear(encoded.x), srgb_to_linear(encoded.y), srgb_to_linear(encoded.z)};
}

glm::vec3 linear_to_srgb(glm::vec3 linear) noexcept {
    return {linear_to_srgb(linear.x), linear_to_srgb(linear.y), linear_to_srgb(linear.z)};
}

} // namespace orrery::render
