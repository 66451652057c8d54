#include <orrery/render/color.hpp>

#include <algorithm>
#include <cmath>

namespace orrery::render {

float srgb_to_linear(float encoded) noexcept {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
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
