#include <orrery/postfx/settings.hpp>

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

namespace orrery::postfx {

namespace {

std::string number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

Error range_error(std::string_view flag, std::string_view expected, double got) {
    return Error{"", 0, fmt::format("{}: expected {}, got {}", flag, expected, number(got))};
}

} // namespace

Status validate(const Settings& s) {
    // !(x >= 0) also rejects NaN.
    if (!(s.threshold >= 0.0f) || !std::isfinite(s.threshold)) {
        return range_error("--bloom-threshold", "a finite value >= 0", s.threshold);
    }
    if (!(s.knee >= 0.0f) || !std::isfinite(s.knee)) {
        return range_error("--bloom-knee", "a finite value >= 0", s.knee);
    }
    if (!(s.strength >= 0.0f) || !std::isfinite(s.strength)) {
        return range_error("--bloom-strength", "a finite value >= 0", s.strength);
    }
    if (s.blur_passes < 0 || s.blur_passes > 64) {
        return range_error("--blur-passes", "a count in [0, 64]", s.blur_passes);
    }
    if (!(s.tap_offset > 0.0f) || !std::isfinite(s.tap_offset)) {
        return range_error("--blur-offset", "a finite value > 0", s.tap_offset);
    }
    if (s.chain_levels < 1 || s.chain_levels > 16) {
        return range_error("--bloom-levels", "a count in [1, 16]", s.chain_levels);
    }
    if (!(s.exposure > 0.0f) || !std::isfinite(s.exposure)) {
        return range_error("--exposure", "a finite value > 0", s.exposure);
    }
    if (!(s.gamma >= 0.0f) || !std::isfinite(s.gamma)) {
        return range_error("--gamma", "a finite value > 0 (or 0 / srgb: the sRGB curve)", s.gamma);
    }
    return Ok{};
}

std::string_view to_string(BloomMode mode) noexcept {
    switch (mode) {
    case BloomMode::Off:
        return "off";
    case BloomMode::PingPong:
        return "pingpong";
    case BloomMode::Chain:
        return "chain";
    }
    return "?";
}

std::string_view to_string(ToneMapper mapper) noexcept {
    switch (mapper) {
    case ToneMapper::None:
        return "none";
    case ToneMapper::Exposure:
        return "exposure";
    case ToneMapper::Reinhard:
        return "reinhard";
    case ToneMapper::Aces:
        return "aces";
    }
    return "?";
}

std::optional<BloomMode> parse_bloom_mode(std::string_view name) noexcept {
    for (BloomMode mode : {BloomMode::Off, BloomMode::PingPong, BloomMode::Chain}) {
        if (name == to_string(mode)) {
            return mode;
        }
    }
    return std::nullopt;
}

std::optional<ToneMapper> parse_tone_mapper(std::string_view name) noexcept {
    for (ToneMapper mapper :
         {ToneMapper::None, ToneMapper::Exposure, ToneMapper::Reinhard, ToneMapper::Aces}) {
        if (name == to_string(mapper)) {
            return mapper;
        }
    }
    return std::nullopt;
}

std::optional<float> parse_gamma(std::string_view text) noexcept {
    if (text == "srgb") {
        return 0.0f;
    }
    float value = 0.0f;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size() ||
        !std::isfinite(value) || !(value > 0.0f)) {
        return std::nullopt;
    }
    return value;
}

} // namespace orrery::postfx
