// render/color.hpp without GL: the sRGB curves.

#include <doctest/doctest.h>

#include <cmath>

#include <orrery/render/color.hpp>

using orrery::render::linear_to_srgb;
using orrery::render::srgb_to_linear;

namespace {

// The IEC 61966-2-1 decoding, written out here as the library's comment states it.
float curve(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

} // namespace

TEST_CASE("srgb_to_linear of every 8-bit value k / 255 is the curve bit for bit (the table)") {
    for (int k = 0; k < 256; ++k) {
        const float encoded = static_cast<float>(k) / 255.0f;
        CHECK(srgb_to_linear(encoded) == curve(encoded));
    }
    CHECK(srgb_to_linear(0.0f) == 0.0f);
    CHECK(srgb_to_linear(1.0f) == doctest::Approx(1.0f).epsilon(1e-6));
    // 188 / 255 = 0.737..., decoded 0.5 to three digits (the usual "middle grey" pair).
    CHECK(srgb_to_linear(188.0f / 255.0f) == doctest::Approx(0.5029f).epsilon(1e-3));
}

TEST_CASE("srgb_to_linear of values between the 8-bit ones and outside [0, 1] is the curve") {
    // Not one of the table's inputs: half steps, values next to a table input, out of range.
    const float values[] = {0.5f / 255.0f,
                            127.5f / 255.0f,
                            std::nextafter(0.5f, 1.0f),
                            std::nextafter(100.0f / 255.0f, 0.0f),
                            0.04045f,
                            -0.25f,
                            1.5f,
                            3.0f};
    for (const float v : values) {
        CAPTURE(v);
        CHECK(srgb_to_linear(v) == curve(v));
    }
}

TEST_CASE("linear_to_srgb inverts srgb_to_linear on the 8-bit values to within a rounding") {
    for (int k = 0; k < 256; ++k) {
        const float encoded = static_cast<float>(k) / 255.0f;
        CHECK(linear_to_srgb(srgb_to_linear(encoded)) == doctest::Approx(encoded).epsilon(1e-5));
    }
}
