#pragma once
// The knobs of the post-processing pipeline, with the defaults the engine documents (--help,
// docs/postfx.md), and their names on the command line.

#include <optional>
#include <string_view>

#include <orrery/geometry/result.hpp>

namespace orrery::postfx {

/// How bright light spreads.
enum class BloomMode {
    Off,      ///< no bright pass, no blur: the composite only tone maps
    PingPong, ///< the report's separable Gaussian, ping-ponged between two full-size targets
    Chain,    ///< a half-size downsample/upsample mip chain (Jimenez, SIGGRAPH 2014)
};

/// HDR -> [0, 1] curves, applied to x = colour * exposure (per channel).
enum class ToneMapper {
    None,     ///< x (an 8-bit output clamps it to [0, 1]; a float output keeps it)
    Exposure, ///< 1 - exp(-x), the report's
    Reinhard, ///< x / (1 + x)
    Aces,     ///< Narkowicz's ACES fit: clamp(x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14), 0, 1)
};

struct Settings {
    BloomMode bloom = BloomMode::Chain;
    /// Bright-pass threshold on luminance dot(rgb, (0.2126, 0.7152, 0.0722)), linear units, >= 0.
    /// With knee 0 a pixel passes whole when its luminance is > threshold (the report's test).
    float threshold = 1.0f;
    /// Soft knee half-width, luminance units, >= 0: the pass weight rises from 0 at
    /// threshold - knee to 1 at threshold + knee along two quadratic arcs (formulas.hpp).
    float knee = 0.0f;
    /// Bloom is added to the scene times this, >= 0.
    float strength = 1.0f;

    /// PingPong: number of one-direction passes (horizontal, vertical, horizontal, ...); 0 blurs
    /// nothing (the bloom is the bright pass). In [0, 64]; the report used 10.
    int blur_passes = 10;
    /// PingPong: distance between taps in texels (the report's u_TexOffsetCoeff), > 0.
    float tap_offset = 1.0f;
    /// PingPong: merge pairs of taps into one bilinear fetch (9 taps in 5 fetches). The merge is
    /// exact only for tap_offset == 1; any other offset always uses the 9 plain taps.
    bool linear_taps = true;

    /// Chain: number of levels (the first is a quarter of the HDR size per axis, each next one
    /// half the previous), in [1, 16]. A chain stops early when a level would be narrower than
    /// one pixel (postfx::chain_levels()). The default 5 ends at 1/64 of the size.
    int chain_levels = 5;
    /// Chain: weight each pixel of the first level's 4x4 average by 1 / (1 + luminance) (Karis)
    /// so that single very bright pixels do not flicker into large blobs.
    bool karis_average = true;

    ToneMapper tone_mapper = ToneMapper::Exposure;
    /// Linear multiplier applied before the tone curve, > 0.
    float exposure = 1.0f;
    /// Output encoding: value^(1 / gamma) for gamma > 0 (1 stores linear values); 0 selects the
    /// exact sRGB curve on the value clamped to [0, 1], as render::SrgbResolve (so bloom off,
    /// ToneMapper::None, exposure 1, gamma 0 reproduces that resolve). >= 0.
    float gamma = 2.2f;
};

/// Checks every field's range. The error message names the field as its command-line flag
/// (e.g. "--exposure: expected a value > 0, got -1").
[[nodiscard]] Status validate(const Settings& settings);

/// "off", "pingpong", "chain".
[[nodiscard]] std::string_view to_string(BloomMode mode) noexcept;
/// "none", "exposure", "reinhard", "aces".
[[nodiscard]] std::string_view to_string(ToneMapper mapper) noexcept;
[[nodiscard]] std::optional<BloomMode> parse_bloom_mode(std::string_view name) noexcept;
[[nodiscard]] std::optional<ToneMapper> parse_tone_mapper(std::string_view name) noexcept;
/// "srgb" -> 0 (the sRGB curve), or a finite decimal number > 0 (the whole text); else nullopt.
[[nodiscard]] std::optional<float> parse_gamma(std::string_view text) noexcept;

} // namespace orrery::postfx
