#include "options.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include <orrery/geometry/input_text.hpp>

namespace orrery::engine {

namespace {

std::string show(float value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

// A CLI11 check: the text is a finite number >= min (> min when `strict`).
CLI::Validator number_at_least(float min, bool strict) {
    const std::string bound = std::string(strict ? "> " : ">= ") + show(min);
    return CLI::Validator(
        [min, strict, bound](std::string& text) -> std::string {
            const std::optional<double> value = parse_cli_number(text);
            if (!value || (strict ? !(*value > min) : !(*value >= min))) {
                return "expected a finite number " + bound + ", got " + geometry::quoted(text);
            }
            return {};
        },
        "NUMBER " + bound);
}

} // namespace

void add_postfx_options(CLI::App& app, postfx::Settings& s) {
    const postfx::Settings d = s;
    const std::string group = "Post-processing (--headless, and the window's start; off with "
                              "--no-postfx; docs/postfx.md)";
    app.add_option_function<std::string>(
           "--bloom", [&s](const std::string& name) { s.bloom = *postfx::parse_bloom_mode(name); },
           "Bloom: chain (mip chain, fast), pingpong (the report's Gaussian) or off [" +
               std::string(to_string(d.bloom)) + "]")
        ->check(CLI::IsMember({"chain", "pingpong", "off"}))
        ->group(group);
    app.add_option("--bloom-threshold", s.threshold,
                   "Bright-pass luminance threshold, linear [" + show(d.threshold) + "]")
        ->check(number_at_least(0.0f, false))
        ->group(group);
    app.add_option("--bloom-knee", s.knee,
                   "Soft-knee half-width around the threshold; 0 = hard [" + show(d.knee) + "]")
        ->check(number_at_least(0.0f, false))
        ->group(group);
    app.add_option("--bloom-strength", s.strength,
                   "Bloom added to the scene times this [" + show(d.strength) + "]")
        ->check(number_at_least(0.0f, false))
        ->group(group);
    app.add_option("--bloom-levels", s.chain_levels,
                   "Chain: levels, from 1/4 size, each half the previous [" +
                       std::to_string(d.chain_levels) + "]")
        ->check(CLI::Range(1, 16))
        ->group(group);
    app.add_option("--blur-passes", s.blur_passes,
                   "Ping-pong: one-direction Gaussian passes [" + std::to_string(d.blur_passes) +
                       "]")
        ->check(CLI::Range(0, 64))
        ->group(group);
    app.add_option("--blur-offset", s.tap_offset,
                   "Ping-pong: texels between taps [" + show(d.tap_offset) + "]")
        ->check(number_at_least(0.0f, true))
        ->group(group);
    app.add_option("--exposure", s.exposure,
                   "Multiplier before the tone curve [" + show(d.exposure) + "]")
        ->check(number_at_least(0.0f, true))
        ->group(group);
    app.add_option_function<std::string>(
           "--tonemap",
           [&s](const std::string& name) { s.tone_mapper = *postfx::parse_tone_mapper(name); },
           "Tone curve: exposure (1 - e^-x, the report's), reinhard, aces or none [" +
               std::string(to_string(d.tone_mapper)) + "]")
        ->check(CLI::IsMember({"exposure", "reinhard", "aces", "none"}))
        ->group(group);
    app.add_option_function<std::string>(
           "--gamma", [&s](const std::string& text) { s.gamma = *postfx::parse_gamma(text); },
           "Output encoding: value^(1/G) for a number G > 0, or srgb (the exact sRGB curve) [" +
               (d.gamma == 0.0f ? std::string("srgb") : show(d.gamma)) + "]")
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
                return postfx::parse_gamma(text)
                           ? std::string{}
                           : "expected srgb or a finite number > 0, got '" + text + "'";
            },
            "srgb|G"))
        ->group(group);
}

} // namespace orrery::engine
