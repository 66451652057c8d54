// Tone mapping and gamma: rendered pixels equal the formulas (formulas.hpp) for a grid of inputs,
// exposures and gammas, for every tone mapper, read back as floats and as 8-bit values.

#include "postfx_fixture.hpp"

#include <orrery/postfx/formulas.hpp>

using namespace orrery::postfx;
using namespace orrery::postfx::testing;

namespace {

// 16 x 16 inputs from 0 to ~50, log-spaced, different per channel.
Hdr input_grid() {
    Hdr scene(16, 16);
    for (int i = 0; i < 256; ++i) {
        const float v = i == 0 ? 0.0f : 0.001f * std::pow(1.045f, static_cast<float>(i));
        scene.pixels[static_cast<std::size_t>(i)] = {v, v * 0.5f, v * 2.0f};
    }
    return scene;
}

glm::vec3 expected(glm::vec3 c, const Settings& s) {
    return encode_gamma(tone_map(c, s.tone_mapper, s.exposure), s.gamma);
}

} // namespace

TEST_CASE("tone mapped pixels equal the formulas for every mapper, exposure and gamma") {
    PostfxFixture gl(16);
    const Hdr scene = gl.upload(input_grid());
    for (const ToneMapper mapper :
         {ToneMapper::None, ToneMapper::Exposure, ToneMapper::Reinhard, ToneMapper::Aces}) {
        for (const float exposure : {0.25f, 1.0f, 3.0f}) {
            for (const float gamma : {1.0f, 2.2f, 2.4f, 0.0f}) {
                CAPTURE(to_string(mapper));
                CAPTURE(exposure);
                CAPTURE(gamma);
                Settings s;
                s.bloom = BloomMode::Off;
                s.tone_mapper = mapper;
                s.exposure = exposure;
                s.gamma = gamma;
                const Hdr out = gl.apply(s);
                float worst = 0.0f;
                for (std::size_t i = 0; i < scene.pixels.size(); ++i) {
                    const glm::vec3 want = expected(scene.pixels[i], s);
                    for (int c = 0; c < 3; ++c) {
                        // The inputs are the exact stored halves; the output is float. What is
                        // left is llvmpipe's exp2/log2 approximations in exp() and pow() against
                        // the C library: measured up to 6e-5 relative (values below 0.1 are
                        // compared absolutely, as if 0.1).
                        const float err = std::abs(out.pixels[i][c] - want[c]) /
                                          std::max(std::abs(want[c]), 0.1f);
                        worst = std::max(worst, err);
                    }
                }
                INFO("largest relative error " << worst);
                CHECK(worst <= 1e-4f);
            }
        }
    }
}

TEST_CASE("an 8-bit output holds the formula rounded to the nearest of 255 steps") {
    PostfxFixture gl(16);
    const Hdr scene = gl.upload(input_grid());
    for (const ToneMapper mapper : {ToneMapper::Exposure, ToneMapper::Aces, ToneMapper::None}) {
        CAPTURE(to_string(mapper));
        Settings s;
        s.bloom = BloomMode::Off;
        s.tone_mapper = mapper;
        s.exposure = 1.5f;
        const orrery::render::Image out = gl.apply8(s);
        int off_by_one = 0;
        for (int y = 0; y < 16; ++y) {
            for (int x = 0; x < 16; ++x) {
                const glm::vec3 want = glm::clamp(expected(scene.at(x, y), s), 0.0f, 1.0f) * 255.0f;
                const auto p = out.at(x, y);
                const int got[3] = {p.r, p.g, p.b};
                for (int c = 0; c < 3; ++c) {
                    // Exact except where the float result sits within ~1e-5 of a rounding
                    // boundary (k + 0.5) / 255: then either neighbour is right.
                    const float d = std::abs(static_cast<float>(got[c]) - want[c]);
                    CHECK(d <= 0.5f + 1e-3f);
                    off_by_one += d > 0.5f ? 1 : 0;
                }
                CHECK(p.a == 255);
            }
        }
        CHECK(off_by_one <= 3);
    }
}
