// The CPU formulas (formulas.hpp) and settings parsing/validation: no GL.

#include <doctest/doctest.h>

#include <cmath>
#include <numeric>

#include <orrery/postfx/formulas.hpp>
#include <orrery/postfx/settings.hpp>

using namespace orrery::postfx;

TEST_CASE("the report's Gaussian kernel sums to 1 over its 9 taps (to its 7 printed digits)") {
    float sum = gaussian_weights[0];
    for (std::size_t i = 1; i < gaussian_weights.size(); ++i) {
        sum += 2.0f * gaussian_weights[i];
    }
    CHECK(std::abs(sum - 1.0f) < 1e-6f);
}

TEST_CASE("linear taps merge pairs of weights at their weighted mean offset") {
    const LinearTaps taps = linear_taps();
    const auto& w = gaussian_weights;
    CHECK(taps.weights[0] == w[0]);
    CHECK(taps.weights[1] == doctest::Approx(0.3162162f).epsilon(1e-6));
    CHECK(taps.weights[2] == doctest::Approx(0.0702700f).epsilon(1e-6));
    // The classic values: 1.3846153846 and 3.2307692308 texels.
    CHECK(taps.offsets[1] == doctest::Approx(1.3846153846f).epsilon(1e-6));
    CHECK(taps.offsets[2] == doctest::Approx(3.2307692308f).epsilon(1e-6));
    // A bilinear fetch at offset o between texels a and a+1 weighs them (a+1-o) and (o-a):
    // scaled by the merged weight this gives back the two original weights.
    CHECK(taps.weights[1] * (2.0f - taps.offsets[1]) == doctest::Approx(w[1]).epsilon(1e-6));
    CHECK(taps.weights[1] * (taps.offsets[1] - 1.0f) == doctest::Approx(w[2]).epsilon(1e-6));
    CHECK(taps.weights[2] * (4.0f - taps.offsets[2]) == doctest::Approx(w[3]).epsilon(1e-6));
    CHECK(taps.weights[2] * (taps.offsets[2] - 3.0f) == doctest::Approx(w[4]).epsilon(1e-6));
}

TEST_CASE("luminance uses the Rec. 709 weights") {
    CHECK(luminance({1, 0, 0}) == doctest::Approx(0.2126f));
    CHECK(luminance({0, 1, 0}) == doctest::Approx(0.7152f));
    CHECK(luminance({0, 0, 1}) == doctest::Approx(0.0722f));
    CHECK(luminance({1, 1, 1}) == doctest::Approx(1.0f));
}

TEST_CASE("the hard bright pass keeps pixels strictly above the threshold whole") {
    CHECK(bright_weight(0.99f, 1.0f, 0.0f) == 0.0f);
    CHECK(bright_weight(1.0f, 1.0f, 0.0f) == 0.0f); // the report's test is '>'
    CHECK(bright_weight(1.01f, 1.0f, 0.0f) == 1.0f);
    const glm::vec3 c{3.0f, 2.0f, 1.0f};
    CHECK(bright_pass(c, 1.0f, 0.0f) == c);
    CHECK(bright_pass(c * 0.1f, 1.0f, 0.0f) == glm::vec3(0.0f));
}

TEST_CASE("the soft knee is 0 below t-k, 1 above t+k, 1/2 at t, quadratic and C1 between") {
    const float t = 1.0f;
    const float k = 0.5f;
    CHECK(bright_weight(0.5f, t, k) == 0.0f);
    CHECK(bright_weight(0.4f, t, k) == 0.0f);
    CHECK(bright_weight(1.5f, t, k) == 1.0f);
    CHECK(bright_weight(3.0f, t, k) == 1.0f);
    CHECK(bright_weight(1.0f, t, k) == doctest::Approx(0.5f));
    // Lower arc 2x^2 with x = (l - t + k) / 2k: at l = 0.75, x = 0.25 -> 0.125.
    CHECK(bright_weight(0.75f, t, k) == doctest::Approx(0.125f));
    // Upper arc mirrors it: at l = 1.25, 1 - 0.125.
    CHECK(bright_weight(1.25f, t, k) == doctest::Approx(0.875f));
    // Monotonic, continuous, and with a continuous slope (no jump between neighbouring steps).
    float previous = 0.0f;
    float previous_slope = 0.0f;
    const float h = 1e-3f;
    for (float l = 0.3f; l < 1.7f; l += h) {
        const float w = bright_weight(l, t, k);
        CHECK(w >= previous);
        const float slope = (w - previous) / h;
        CHECK(std::abs(slope - previous_slope) < 0.05f);
        previous = w;
        previous_slope = slope;
    }
}

TEST_CASE("tone curves match their textbook forms") {
    const glm::vec3 c{0.5f, 1.0f, 4.0f};
    const glm::vec3 e = tone_map(c, ToneMapper::Exposure, 2.0f);
    CHECK(e.r == doctest::Approx(1.0f - std::exp(-1.0f)));
    CHECK(e.b == doctest::Approx(1.0f - std::exp(-8.0f)));
    const glm::vec3 r = tone_map(c, ToneMapper::Reinhard, 1.0f);
    CHECK(r.r == doctest::Approx(1.0f / 3.0f));
    CHECK(r.g == doctest::Approx(0.5f));
    const glm::vec3 n = tone_map(c, ToneMapper::None, 0.5f);
    CHECK(n == glm::vec3(0.25f, 0.5f, 2.0f)); // no clamp: the output format decides
    const glm::vec3 a = tone_map({0.0f, 1.0f, 100.0f}, ToneMapper::Aces, 1.0f);
    CHECK(a.r == 0.0f);
    CHECK(a.g == doctest::Approx(2.54f / 3.16f));
    CHECK(a.b == 1.0f); // Narkowicz's fit tends to 2.51 / 2.43 > 1 and is clamped
    const glm::vec3 g = encode_gamma({0.25f, 1.0f, 0.0f}, 2.0f);
    CHECK(g.r == doctest::Approx(0.5f));
    CHECK(g.g == 1.0f);
    CHECK(g.b == 0.0f);
    // gamma 0: the sRGB curve on the clamped value (linear toe, then the 1/2.4 power).
    const glm::vec3 srgb = encode_gamma({0.002f, 0.5f, 3.0f}, 0.0f);
    CHECK(srgb.r == doctest::Approx(0.002f * 12.92f));
    CHECK(srgb.g == doctest::Approx(0.735357f).epsilon(1e-5));
    CHECK(srgb.b == doctest::Approx(1.0f)); // 1.055 - 0.055 in float
}

TEST_CASE("settings: defaults are valid, every out-of-range field is named by its flag") {
    CHECK(validate(Settings{}).ok());
    const auto error_of = [](Settings s) {
        const orrery::Status status = validate(s);
        REQUIRE_FALSE(status.ok());
        return status.error().message;
    };
    Settings s;
    s.exposure = 0.0f;
    CHECK(error_of(s) == "--exposure: expected a finite value > 0, got 0");
    s = {};
    s.gamma = -1.0f;
    CHECK(error_of(s) ==
          "--gamma: expected a finite value > 0 (or 0 / srgb: the sRGB curve), got -1");
    s.gamma = 0.0f;
    CHECK(validate(s).ok());
    s = {};
    s.threshold = std::nanf("");
    CHECK(error_of(s).starts_with("--bloom-threshold:"));
    s = {};
    s.blur_passes = -1;
    CHECK(error_of(s) == "--blur-passes: expected a count in [0, 64], got -1");
    s = {};
    s.chain_levels = 0;
    CHECK(error_of(s).starts_with("--bloom-levels:"));
    s = {};
    s.knee = -0.5f;
    CHECK(error_of(s).starts_with("--bloom-knee:"));
    s = {};
    s.strength = INFINITY;
    CHECK(error_of(s).starts_with("--bloom-strength:"));
    s = {};
    s.tap_offset = 0.0f;
    CHECK(error_of(s).starts_with("--blur-offset:"));
}

TEST_CASE("settings: names round-trip and unknown names are rejected") {
    for (BloomMode m : {BloomMode::Off, BloomMode::PingPong, BloomMode::Chain}) {
        CHECK(parse_bloom_mode(to_string(m)) == m);
    }
    for (ToneMapper m :
         {ToneMapper::None, ToneMapper::Exposure, ToneMapper::Reinhard, ToneMapper::Aces}) {
        CHECK(parse_tone_mapper(to_string(m)) == m);
    }
    CHECK_FALSE(parse_bloom_mode("gaussian").has_value());
    CHECK_FALSE(parse_tone_mapper("ACES").has_value());
    CHECK(parse_gamma("srgb") == 0.0f);
    CHECK(parse_gamma("2.2") == 2.2f);
    CHECK(parse_gamma("1") == 1.0f);
    for (const char* bad : {"", "0", "-1", "2.2x", "nan", "inf", "SRGB", " 2"}) {
        CAPTURE(bad);
        CHECK_FALSE(parse_gamma(bad).has_value());
    }
    CHECK(Settings{}.bloom == BloomMode::Chain);
    CHECK(Settings{}.gamma == 2.2f);
}
