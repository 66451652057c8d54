#pragma once
// sRGB transfer functions (IEC 61966-2-1), for converting display colours (such as the 0-255
// colours of a scene file) to the linear values the renderer works in, and back.

#include <glm/vec3.hpp>

namespace orrery::render {

/// Display (sRGB-encoded) value in [0, 1] to linear light.
[[nodiscard]] float srgb_to_linear(float encoded) noexcept;
/// Linear light in [0, 1] to its sRGB encoding (values outside are clamped first).
[[nodiscard]] float linear_to_srgb(float linear) noexcept;
[[nodiscard]] glm::vec3 srgb_to_linear(glm::vec3 encoded) noexcept;
[[nodiscard]] glm::vec3 linear_to_srgb(glm::vec3 linear) noexcept;

} // namespace orrery::render
