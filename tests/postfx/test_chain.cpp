// The downsample/upsample chain: symmetry, a radius growing with the level count, energy, the
// Karis average against fireflies, and uniform regions passing unchanged.

#include "postfx_fixture.hpp"

using namespace orrery::postfx;
using namespace orrery::postfx::testing;

namespace {

// A 2x2 block centred on the image centre: the centre is a corner of every level's grid, so a
// correct chain gives an output symmetric under both mirrors and the transpose.
Hdr centred_block(int size, glm::vec3 value) {
    Hdr scene(size, size);
    for (int y = size / 2 - 1; y <= size / 2; ++y) {
        for (int x = size / 2 - 1; x <= size / 2; ++x) {
            scene.at(x, y) = value;
        }
    }
    return scene;
}

// sqrt(sum r^2 l / sum l) about the image centre, on luminance-like green.
double radius(const Hdr& bloom) {
    double moment = 0.0;
    double mass = 0.0;
    const double c = bloom.width / 2.0;
    for (int y = 0; y < bloom.height; ++y) {
        for (int x = 0; x < bloom.width; ++x) {
            const double dx = x + 0.5 - c;
            const double dy = y + 0.5 - c;
            const double v = bloom.at(x, y).g;
            moment += (dx * dx + dy * dy) * v;
            mass += v;
        }
    }
    return std::sqrt(moment / mass);
}

} // namespace

TEST_CASE("the chain's output is symmetric about a centred source") {
    PostfxFixture gl(64);
    const Hdr scene = gl.upload(centred_block(64, {8.0f, 4.0f, 2.0f}));
    Settings s = linear_settings(BloomMode::Chain);
    s.chain_levels = 5;
    const Hdr bloom = difference(gl.apply(s), scene);
    save(bloom, "chain_symmetric", 4.0f);
    float peak = 0.0f;
    float worst = 0.0f;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const float v = bloom.at(x, y).r;
            peak = std::max(peak, v);
            worst = std::max({worst, std::abs(v - bloom.at(63 - x, y).r),
                              std::abs(v - bloom.at(x, 63 - y).r), std::abs(v - bloom.at(y, x).r)});
        }
    }
    INFO("peak " << peak << ", largest asymmetry " << worst);
    REQUIRE(peak > 0.0f);
    // Mirrored pixels take the same path through mirrored taps; only the order of the float sums
    // and the half stores differ: a few 2^-11 of the peak.
    CHECK(worst <= 4.0f * half_store * peak);
}

TEST_CASE("the chain's radius grows with its level count") {
    PostfxFixture gl(256);
    const Hdr scene = gl.upload(centred_block(256, glm::vec3(4.0f)));
    double previous = 0.0;
    // 5 levels (the default) end at 8 x 8 here; a 6th at 4 x 4 meets the image's edges.
    for (int levels = 1; levels <= 5; ++levels) {
        CAPTURE(levels);
        Settings s = linear_settings(BloomMode::Chain);
        s.chain_levels = levels;
        const double r = radius(difference(gl.apply(s), scene));
        MESSAGE("levels " << levels << ": radius " << r << " px");
        CHECK(r > previous * 1.3);
        previous = r;
    }
    CHECK(chain_levels(gl.width, gl.height, 6) == 6);
    CHECK(chain_levels(gl.width, gl.height, 16) == 7); // 256 -> 64 -> 32 ... 1
    CHECK(chain_levels(5, 300, 16) == 2);              // ceil(5 / 4) = 2 -> 1 -> 0
    CHECK(chain_levels(4, 300, 16) == 1);              // 1 -> 0
}

TEST_CASE("without the Karis average the chain conserves energy, with it, fireflies shrink") {
    PostfxFixture gl(256);
    const Hdr scene = gl.upload(centred_block(256, {8.0f, 4.0f, 2.0f}));
    Settings s = linear_settings(BloomMode::Chain);
    s.chain_levels = 3;
    s.karis_average = false;
    const glm::vec3 plain = total(difference(gl.apply(s), scene));
    const glm::vec3 in = total(scene);
    // Every downsample and upsample is a normalised filter; the sum moves only by the stores'
    // truncation: a value passes through at most 2 stores per level (down, then up + add).
    for (int c = 0; c < 3; ++c) {
        CAPTURE(c);
        CHECK(plain[c] <= in[c] * (1.0f + 1e-5f));
        CHECK(plain[c] >= in[c] * (1.0f - 6.0f * half_store));
    }
    // A firefly: one texel 10x brighter than another. Without Karis its bloom grows 10x; with
    // it, the first downsample weighs each group of four 2x2 boxes by 1 / (1 + luminance), so
    // the bloom of a lone very bright texel grows much less than the texel.
    const auto firefly_bloom = [&](float scale, bool karis) {
        Hdr one(256, 256);
        one.at(128, 128) = glm::vec3(0.8f, 0.4f, 0.2f) * scale;
        const Hdr stored = gl.upload(one);
        s.karis_average = karis;
        return total(difference(gl.apply(s), stored)).g;
    };
    const float plain_ratio = firefly_bloom(1000.0f, false) / firefly_bloom(100.0f, false);
    const float karis_ratio = firefly_bloom(1000.0f, true) / firefly_bloom(100.0f, true);
    MESSAGE("firefly x10 -> bloom x" << plain_ratio << " plain, x" << karis_ratio << " Karis");
    CHECK(plain_ratio == doctest::Approx(10.0f).epsilon(1e-2));
    // Dest texels whose five groups all hold the firefly are not suppressed (the weights
    // normalise away); their neighbours are. Measured x5.2 for x10.
    CHECK(karis_ratio < 0.6f * plain_ratio);
}

TEST_CASE("a uniform bright region comes out of the chain unchanged (Karis or not)") {
    PostfxFixture gl(64);
    const Hdr scene = gl.upload(Hdr(64, 64, {3.0f, 2.0f, 1.5f}));
    for (const bool karis : {false, true}) {
        CAPTURE(karis);
        Settings s = linear_settings(BloomMode::Chain);
        s.karis_average = karis;
        s.chain_levels = 4;
        const Hdr bloom = difference(gl.apply(s), scene);
        for (const glm::vec3& p : bloom.pixels) {
            // Averages of equal values; Karis' normalisation sum / total is a hair below the value
            // in float, and each of the 2 stores per level may truncate it by one step.
            CHECK(std::abs(p.r - 3.0f) <= 3.0f * 8.0f * half_store);
            CHECK(std::abs(p.b - 1.5f) <= 1.5f * 8.0f * half_store);
        }
    }
}
