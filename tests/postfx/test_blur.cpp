// The ping-pong Gaussian: kernel weights, 9 taps = 5 bilinear fetches, energy, tap offset.
// Read through the composite with ToneMapper::None, exposure 1, gamma 1 into an RGBA32F target,
// so output - scene is the bloom exactly as the last blur pass stored it (RGBA16F).

#include "postfx_fixture.hpp"

#include <orrery/postfx/formulas.hpp>

using namespace orrery::postfx;
using namespace orrery::postfx::testing;

namespace {

// 1 2 4 are exact in half precision, so the only rounding is the two passes' stores.
const glm::vec3 texel_value{4.0f, 2.0f, 1.0f};

float weight(int d) {
    const int a = std::abs(d);
    return a < 5 ? gaussian_weights[static_cast<std::size_t>(a)] : 0.0f;
}

} // namespace

TEST_CASE("one horizontal and one vertical pass spread a single texel by w|dx| * w|dy|") {
    for (const bool linear : {false, true}) {
        CAPTURE(linear);
        PostfxFixture gl(32);
        Hdr scene(32, 32);
        scene.at(15, 16) = texel_value;
        scene = gl.upload(scene);
        Settings s = linear_settings(BloomMode::PingPong);
        s.blur_passes = 2;
        s.linear_taps = linear;
        const Hdr bloom = difference(gl.apply(s), scene);
        // Each pass stores to RGBA16F: two stores. The linear taps also rely on the sampler's
        // bilinear weights, which llvmpipe computes in float: no extra error measured.
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) {
                const glm::vec3 expected = texel_value * weight(x - 15) * weight(y - 16);
                const glm::vec3 got = bloom.at(x, y);
                for (int c = 0; c < 3; ++c) {
                    INFO("pixel (" << x << ", " << y << ") channel " << c << ": got " << got[c]
                                   << ", expected " << expected[c]);
                    CHECK(std::abs(got[c] - expected[c]) <=
                          2.0f * half_store * expected[c] + 1e-7f);
                }
            }
        }
    }
}

TEST_CASE("the 5-fetch blur equals the 9-tap blur to RGBA16F precision on a random image") {
    PostfxFixture gl(48, 40);
    Hdr scene(48, 40);
    unsigned seed = 12345;
    const auto next = [&seed] {
        seed = seed * 1664525u + 1013904223u;
        return static_cast<float>(seed >> 8) / static_cast<float>(1u << 24);
    };
    for (glm::vec3& p : scene.pixels) {
        p = glm::vec3(next(), next(), next()) * 8.0f;
    }
    scene = gl.upload(scene);
    Settings s = linear_settings(BloomMode::PingPong);
    s.blur_passes = 4;
    s.linear_taps = false;
    const Hdr nine = difference(gl.apply(s), scene);
    s.linear_taps = true;
    const Hdr five = difference(gl.apply(s), scene);
    // Both are stored in half after every pass: the two may round differently at each of the 4
    // stores, so they agree to 4 stores' error relative (the values are all of one magnitude).
    float worst = 0.0f;
    for (std::size_t i = 0; i < nine.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            const float n = nine.pixels[i][c];
            worst = std::max(worst, std::abs(n - five.pixels[i][c]) / n);
        }
    }
    INFO("largest relative difference " << worst);
    CHECK(worst <= 4.0f * half_store);
}

TEST_CASE("ten ping-pong passes conserve the bright image's energy") {
    PostfxFixture gl(64);
    Hdr scene(64, 64);
    // A small blob in the middle; the 5 passes each way reach 20 texels, not the border.
    for (int y = 29; y < 35; ++y) {
        for (int x = 30; x < 33; ++x) {
            scene.at(x, y) =
                glm::vec3(static_cast<float>(x - 28), 3.0f, 0.5f * static_cast<float>(y - 27));
        }
    }
    scene = gl.upload(scene);
    for (const bool linear : {false, true}) {
        CAPTURE(linear);
        Settings s = linear_settings(BloomMode::PingPong);
        s.blur_passes = 10;
        s.linear_taps = linear;
        const Hdr bloom = difference(gl.apply(s), scene);
        const glm::vec3 in = total(scene);
        const glm::vec3 out = total(bloom);
        // The kernel sums to 1 - 6e-7. Each of the 10 stores truncates every texel by less than
        // 2^-10 (0.5 * 2^-10 on average): the sum may only shrink, by less than 10 * 2^-10.
        for (int c = 0; c < 3; ++c) {
            CAPTURE(c);
            CHECK(out[c] <= in[c] * (1.0f + 1e-5f));
            CHECK(out[c] >= in[c] * (1.0f - 10.0f * half_store));
        }
        // And it did spread: the centre lost most of its value.
        CHECK(bloom.at(31, 31).g < 0.5f * scene.at(31, 31).g);
    }
}

TEST_CASE("the tap offset spaces the taps, 5-fetch falls back to 9 taps when it is not 1") {
    // 64 px: texel centres are exact in binary, so taps 2 texels apart land exactly on texels.
    PostfxFixture gl(64);
    Hdr scene(64, 64);
    scene.at(20, 20) = texel_value;
    scene = gl.upload(scene);
    Settings s = linear_settings(BloomMode::PingPong);
    s.blur_passes = 1; // horizontal only
    s.tap_offset = 2.0f;
    s.linear_taps = true;
    const Hdr bloom = difference(gl.apply(s), scene);
    for (int dx = -10; dx <= 10; ++dx) {
        CAPTURE(dx);
        const float expected = dx % 2 == 0 ? texel_value.r * weight(dx / 2) : 0.0f;
        CHECK(std::abs(bloom.at(20 + dx, 20).r - expected) <= half_store * expected + 1e-7f);
        CHECK(bloom.at(20 + dx, 21).r == 0.0f);
    }
}

TEST_CASE("zero blur passes leave the bright pass as the bloom") {
    PostfxFixture gl(16);
    Hdr scene(16, 16, glm::vec3(0.25f));
    scene.at(4, 5) = glm::vec3(3.0f, 2.0f, 2.0f);
    scene = gl.upload(scene);
    Settings s = linear_settings(BloomMode::PingPong);
    s.threshold = 1.0f;
    s.blur_passes = 0;
    const Hdr out = gl.apply(s);
    CHECK(out.at(4, 5) == scene.at(4, 5) * 2.0f); // 3 and 2 are exact halves: no rounding
    CHECK(out.at(5, 5) == scene.at(5, 5));
}
