// The bright pass: below the threshold nothing, above it the whole colour; the soft knee in
// between as formulas.hpp documents. Read through the ping-pong path with 0 blur passes (the
// bloom is then the bright pass itself) and through the chain on uniform regions.

#include "postfx_fixture.hpp"

#include <orrery/postfx/formulas.hpp>

using namespace orrery::postfx;
using namespace orrery::postfx::testing;

namespace {

// 16 x 16 colours of varied hue whose luminance sweeps 0 .. ~3.
Hdr luminance_sweep() {
    Hdr scene(16, 16);
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            const float l = 0.0117f * static_cast<float>(y * 16 + x);
            const glm::vec3 hue{0.5f + 0.5f * std::sin(static_cast<float>(x)),
                                0.5f + 0.5f * std::cos(static_cast<float>(y)), 0.7f};
            scene.at(x, y) = hue * (l / luminance(hue));
        }
    }
    return scene;
}

void check_bright_pass(float threshold, float knee) {
    PostfxFixture gl(16);
    const Hdr scene = gl.upload(luminance_sweep());
    Settings s = linear_settings(BloomMode::PingPong);
    s.blur_passes = 0;
    s.threshold = threshold;
    s.knee = knee;
    const Hdr bright = difference(gl.apply(s), scene);
    int below = 0;
    int above = 0;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            const glm::vec3 c = scene.at(x, y);
            const float l = luminance(c);
            if (knee == 0.0f && std::abs(l - threshold) < 1e-4f) {
                continue; // too close to call between CPU and GPU float dot products
            }
            const glm::vec3 expected = bright_pass(c, threshold, knee);
            (l > threshold ? above : below) += 1;
            for (int i = 0; i < 3; ++i) {
                INFO("(" << x << ", " << y << ") luminance " << l << " channel " << i << ": got "
                         << bright.at(x, y)[i] << ", expected " << expected[i]);
                // The bright pass is stored in half: relative 2^-11, plus float noise in the
                // knee's polynomial.
                CHECK(std::abs(bright.at(x, y)[i] - expected[i]) <=
                      half_store * expected[i] + 1e-6f);
            }
        }
    }
    CHECK(below > 20);
    CHECK(above > 20);
}

} // namespace

TEST_CASE("hard threshold: below gives zero, above gives the colour") {
    check_bright_pass(1.0f, 0.0f);
    check_bright_pass(0.3f, 0.0f);
}

TEST_CASE("soft knee: the weight follows the documented curve") {
    check_bright_pass(1.0f, 0.5f);
    check_bright_pass(1.5f, 1.0f);
}

TEST_CASE("the chain thresholds pixels, not 2x2 averages") {
    // Columns alternate 2.0 (above 1.5) and 1.0 (below): a per-pixel bright pass keeps half the
    // pixels and the chain spreads them to an average of 1.0; thresholding 2x2 averages (1.5,
    // not above 1.5) would give nothing.
    PostfxFixture gl(128);
    Hdr stripes(128, 128);
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 128; ++x) {
            stripes.at(x, y) = glm::vec3(x % 2 == 0 ? 2.0f : 1.0f);
        }
    }
    const Hdr scene = gl.upload(stripes);
    Settings s = linear_settings(BloomMode::Chain);
    s.threshold = 1.5f;
    s.karis_average = false;
    // Clamp-to-edge makes the borders differ (column -1 repeats column 0, bright); 3 levels
    // reach ~40 px, so the middle 48 x 48 sees only the stripes.
    s.chain_levels = 3;
    const Hdr bloom = difference(gl.apply(s), scene);
    for (int y = 40; y < 88; ++y) {
        for (int x = 40; x < 88; ++x) {
            CHECK(std::abs(bloom.at(x, y).g - 1.0f) <= 4.0f * half_store);
        }
    }
    // And a uniform region below the threshold blooms nothing at all.
    const Hdr dark_scene = gl.upload(Hdr(128, 128, glm::vec3(1.4f)));
    const Hdr dark = gl.apply(s);
    for (const glm::vec3& p : dark.pixels) {
        CHECK(p == dark_scene.at(0, 0));
    }
}

TEST_CASE("the chain's first pass follows the soft knee, with and without the Karis average") {
    // Uniform regions whose luminance lies inside the knee: the chain averages equal pixels, so
    // its bloom there is the one pixel's weighted colour. A first pass with the hard threshold
    // (the variant without KNEE) would give 0 or the whole colour instead.
    PostfxFixture gl(64);
    const glm::vec3 hue{0.9f, 0.6f, 0.3f};
    for (const bool karis : {false, true}) {
        for (const float l : {0.8f, 1.1f, 1.3f}) {
            CAPTURE(karis);
            CAPTURE(l);
            const glm::vec3 c = hue * (l / luminance(hue));
            const Hdr scene = gl.upload(Hdr(64, 64, c));
            Settings s = linear_settings(BloomMode::Chain);
            s.threshold = 1.0f;
            s.knee = 0.5f;
            s.karis_average = karis;
            s.chain_levels = 2;
            const glm::vec3 expected = bright_pass(c, s.threshold, s.knee);
            REQUIRE(expected.g > 0.01f);
            REQUIRE(expected.g < 0.99f * c.g); // inside the knee: part of the colour
            const Hdr bloom = difference(gl.apply(s), scene);
            // The middle, away from the clamped borders; stored in half at every level.
            const glm::vec3 got = bloom.at(32, 32);
            for (int i = 0; i < 3; ++i) {
                INFO("channel " << i << ": got " << got[i] << ", expected " << expected[i]);
                CHECK(std::abs(got[i] - expected[i]) <= 4.0f * half_store * expected[i] + 1e-5f);
            }
        }
    }
}
