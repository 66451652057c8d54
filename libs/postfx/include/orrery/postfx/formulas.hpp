#pragma once
// The pipeline's formulas on the CPU, exactly as the shaders evaluate them (in float). Tests
// compare rendered pixels with these; docs/postfx.md shows the curves.

#include <array>

#include <glm/vec3.hpp>

#include <orrery/postfx/settings.hpp>

namespace orrery::postfx {

/// Rec. 709 luminance: dot(rgb, (0.2126, 0.7152, 0.0722)).
[[nodiscard]] float luminance(glm::vec3 rgb) noexcept;

/// Bright-pass weight for luminance `l`. knee == 0: 1 when l > threshold, else 0 (the report's
/// hard test). knee > 0, with x = (l - threshold + knee) / (2 knee):
///   0 for x <= 0,  2x^2 for 0 < x <= 1/2,  1 - 2(1 - x)^2 for 1/2 < x < 1,  1 for x >= 1.
/// The lower arc is the common quadratic knee ((l - t + k)^2 up to a scale); mirroring it keeps
/// the curve C1 and reaching 1 at threshold + knee, so bright pixels still pass whole (the
/// subtractive curve max(l - t, ...) / l used elsewhere would dim them).
[[nodiscard]] float bright_weight(float l, float threshold, float knee) noexcept;

/// The bright pass of one pixel: rgb * bright_weight(luminance(rgb)).
[[nodiscard]] glm::vec3 bright_pass(glm::vec3 rgb, float threshold, float knee) noexcept;

/// The tone curve of `mapper` applied to colour * exposure (per channel).
[[nodiscard]] glm::vec3 tone_map(glm::vec3 rgb, ToneMapper mapper, float exposure) noexcept;

/// value^(1 / gamma) per channel (values below 0 give 0); gamma == 0: the exact sRGB curve
/// (12.92 v below 0.0031308, else 1.055 v^(1/2.4) - 0.055) of the value clamped to [0, 1].
[[nodiscard]] glm::vec3 encode_gamma(glm::vec3 rgb, float gamma) noexcept;

/// The report's 9-tap Gaussian half kernel: weight of the centre tap and of taps 1..4 texels
/// away (each used on both sides). Sums to 0.9999994 over the 9 taps.
inline constexpr std::array<float, 5> gaussian_weights{0.227027f, 0.1945946f, 0.1216216f, 0.054054f,
                                                       0.016216f};

/// The same kernel as 5 bilinear fetches: the centre, then taps 1+2 and 3+4 merged into one fetch
/// each side with weight w_a + w_b at offset (a w_a + b w_b) / (w_a + w_b) texels.
struct LinearTaps {
    std::array<float, 3> weights;
    std::array<float, 3> offsets; ///< texels
};
[[nodiscard]] LinearTaps linear_taps() noexcept;

} // namespace orrery::postfx
