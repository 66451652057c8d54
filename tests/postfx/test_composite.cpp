// The composite as a whole: bloom off changes nothing but the tone map, a scene without bright
// pixels is unchanged by bloom, NaN and infinity never spread, and a rendered sun glows.

#include "postfx_fixture.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <orrery/geometry/primitives.hpp>
#include <orrery/postfx/formulas.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/render/srgb_resolve.hpp>

using namespace orrery::postfx;
using namespace orrery::postfx::testing;

namespace {

const BloomMode all_modes[] = {BloomMode::Off, BloomMode::PingPong, BloomMode::Chain};

Hdr gradient(int w, int h, float peak) {
    Hdr scene(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const float fx = static_cast<float>(x) / static_cast<float>(w - 1);
            const float fy = static_cast<float>(y) / static_cast<float>(h - 1);
            scene.at(x, y) = peak * glm::vec3(fx, fy, 1.0f - 0.5f * (fx + fy));
        }
    }
    return scene;
}

bool same_bits(const Hdr& a, const Hdr& b) {
    return std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec3)) == 0;
}

} // namespace

TEST_CASE("--bloom off is the tone map of the scene, pixel for pixel") {
    PostfxFixture gl(24, 20);
    const Hdr scene = gl.upload(gradient(24, 20, 6.0f));
    Settings s; // defaults: exposure tone mapping, gamma 2.2
    s.bloom = BloomMode::Off;
    const Hdr out = gl.apply(s);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) {
        const glm::vec3 want =
            encode_gamma(tone_map(scene.pixels[i], s.tone_mapper, s.exposure), s.gamma);
        for (int c = 0; c < 3; ++c) {
            CHECK(std::abs(out.pixels[i][c] - want[c]) <= 1e-4f); // see test_tone_map.cpp
        }
    }
    // Strength 0 is the same program path as off.
    s.bloom = BloomMode::Chain;
    s.strength = 0.0f;
    CHECK(same_bits(gl.apply(s), out));
}

TEST_CASE("bloom off, no tone curve, exposure 1 and gamma 0 reproduce render's sRGB resolve") {
    PostfxFixture gl(32, 24);
    Hdr scene = gradient(32, 24, 1.6f);                // values above 1 clamp
    scene.at(3, 4) = glm::vec3(-1.0f, 0.001f, 0.002f); // negative and the curve's linear toe
    gl.upload(scene);
    auto resolve = orrery::render::SrgbResolve::create();
    REQUIRE(resolve.ok());
    REQUIRE(resolve->resolve(gl.hdr, gl.output.framebuffer(), 32, 24).ok());
    const std::vector<glm::vec4> plain = gl.output.read_float();
    Settings s;
    s.bloom = BloomMode::Off;
    s.tone_mapper = ToneMapper::None;
    s.exposure = 1.0f;
    s.gamma = 0.0f;
    const Hdr ours = gl.apply(s);
    for (std::size_t i = 0; i < plain.size(); ++i) {
        CHECK(ours.pixels[i] == glm::vec3(plain[i])); // the same formula: the same bits
    }
    // And the CPU formula agrees (to llvmpipe's pow, see test_tone_map.cpp).
    const Hdr stored = gl.upload(scene);
    for (std::size_t i = 0; i < plain.size(); ++i) {
        const glm::vec3 want = encode_gamma(stored.pixels[i], 0.0f);
        for (int c = 0; c < 3; ++c) {
            CHECK(std::abs(ours.pixels[i][c] - want[c]) <= 1e-4f);
        }
    }
}

TEST_CASE("into an sRGB target the GL applies the sRGB curve: the formula's bytes, as the "
          "shader's") {
    // The resolve and the composite (gamma 0) write linear values into a destination that
    // stores sRGB, with GL_FRAMEBUFFER_SRGB on, and the curve with pow() into one that does
    // not. Both give the CPU formula's bytes to within one step (the two roundings of a value
    // on a step's edge), the curve's linear toe and the clamps included.
    const int w = 64;
    const int h = 8;
    PostfxFixture gl(w, h);
    Hdr scene(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            // Dark values on the left rows (the toe below 0.0031308), then up past 1.
            const float t = static_cast<float>(y * w + x) / static_cast<float>(w * h - 1);
            scene.at(x, y) = glm::vec3(0.01f * t, t, 1.3f * t * t);
        }
    }
    scene.at(0, 0) = glm::vec3(-0.5f, 0.0f, 2.0f);
    const Hdr stored = gl.upload(scene);
    auto created =
        orrery::render::RenderTarget::create({.width = w,
                                              .height = h,
                                              .colors = {orrery::render::ColorFormat::Srgb8Alpha8},
                                              .depth = false,
                                              .label = "srgb"});
    REQUIRE(created.ok());
    const orrery::render::RenderTarget& srgb_target = *created;
    REQUIRE(orrery::render::stores_srgb(srgb_target.framebuffer()));
    REQUIRE_FALSE(orrery::render::stores_srgb(gl.output8.framebuffer()));
    const auto check_bytes = [&](const orrery::render::Image& image) {
        int worst = 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const glm::vec3 want = encode_gamma(
                    glm::clamp(stored.at(x, y), glm::vec3(0.0f), glm::vec3(1.0f)), 0.0f);
                const auto got = image.at(x, y);
                const int channels[3] = {got.r, got.g, got.b};
                for (int c = 0; c < 3; ++c) {
                    const int expected = static_cast<int>(std::lround(want[c] * 255.0f));
                    worst = std::max(worst, std::abs(channels[c] - expected));
                }
            }
        }
        CHECK(worst <= 1);
    };
    auto resolve = orrery::render::SrgbResolve::create();
    REQUIRE(resolve.ok());
    REQUIRE(resolve->resolve(gl.hdr, srgb_target.framebuffer(), w, h).ok());
    const orrery::render::Image by_gl = srgb_target.read_rgba8();
    check_bytes(by_gl);
    REQUIRE(resolve->resolve(gl.hdr, gl.output8.framebuffer(), w, h).ok());
    const orrery::render::Image by_shader = gl.output8.read_rgba8();
    check_bytes(by_shader);
    CHECK(by_gl.rgba != by_shader.rgba); // the two paths ran (they round a few values apart)
    // The composite with the sRGB curve takes the same path into each.
    Settings s;
    s.bloom = BloomMode::Off;
    s.tone_mapper = ToneMapper::None;
    s.exposure = 1.0f;
    s.gamma = 0.0f;
    REQUIRE(gl.pipeline.apply(s, gl.hdr, srgb_target.framebuffer()).ok());
    CHECK(srgb_target.read_rgba8().rgba == by_gl.rgba);
    REQUIRE(gl.pipeline.apply(s, gl.hdr, gl.output8.framebuffer()).ok());
    CHECK(gl.output8.read_rgba8().rgba == by_shader.rgba);
}

TEST_CASE("a scene without bright pixels is unchanged by either bloom") {
    PostfxFixture gl(40, 32);
    const Hdr scene = gl.upload(gradient(40, 32, 0.9f)); // luminance < 0.9 < threshold 1
    Settings s;
    s.bloom = BloomMode::Off;
    const Hdr off = gl.apply(s);
    for (const BloomMode mode : {BloomMode::PingPong, BloomMode::Chain}) {
        CAPTURE(to_string(mode));
        s.bloom = mode;
        // Bloom of nothing is exactly 0, and x + 0 = x: the same bits.
        CHECK(same_bits(gl.apply(s), off));
    }
    // With a threshold below the scene's luminance the same scene does bloom (the test above
    // can fail).
    s.threshold = 0.1f;
    CHECK_FALSE(same_bits(gl.apply(s), off));
}

TEST_CASE("NaN and infinity in the HDR buffer do not spread") {
    const int w = 40;
    const int h = 36;
    PostfxFixture gl(w, h);
    Hdr clean = gradient(w, h, 4.0f);
    // A bright patch around the broken pixels so every bloom path reads them.
    for (int y = 10; y < 20; ++y) {
        for (int x = 10; x < 20; ++x) {
            clean.at(x, y) = glm::vec3(6.0f, 5.0f, 4.0f);
        }
    }
    const float nan = std::nanf("");
    const float inf = std::numeric_limits<float>::infinity();
    const std::pair<int, int> broken[] = {{12, 12}, {15, 16}, {30, 8}, {0, 0}, {39, 35}};
    Hdr dirty = clean;
    Hdr zeroed = clean;
    dirty.at(12, 12) = glm::vec3(nan, 1.0f, 1.0f);
    dirty.at(15, 16) = glm::vec3(inf);
    dirty.at(30, 8) = glm::vec3(1.0f, -inf, 0.0f);
    dirty.at(0, 0) = glm::vec3(nan);
    dirty.at(39, 35) = glm::vec3(0.0f, 0.0f, inf);
    for (const auto& [x, y] : broken) {
        zeroed.at(x, y) = glm::vec3(0.0f);
    }
    const Hdr stored = gl.upload(dirty);
    REQUIRE(std::isnan(stored.at(12, 12).r));
    REQUIRE(std::isinf(stored.at(15, 16).g));
    REQUIRE(std::isinf(stored.at(30, 8).g));
    for (const BloomMode mode : all_modes) {
        for (const ToneMapper mapper : {ToneMapper::Exposure, ToneMapper::Aces, ToneMapper::None}) {
            CAPTURE(to_string(mode));
            CAPTURE(to_string(mapper));
            Settings s;
            s.bloom = mode;
            s.tone_mapper = mapper;
            s.karis_average = false;
            gl.upload(dirty);
            const Hdr out = gl.apply(s);
            gl.upload(zeroed);
            const Hdr reference = gl.apply(s);
            int bad = 0;
            for (const glm::vec3& p : out.pixels) {
                bad += finite(p) ? 0 : 1;
            }
            CHECK(bad == 0);
            // A broken pixel counts as black, exactly: no neighbour sees anything else.
            CHECK(same_bits(out, reference));
        }
    }
}

TEST_CASE("a rendered emissive sphere glows past its edge with bloom, not without") {
    const int size = 128;
    PostfxFixture gl(size);
    auto renderer = orrery::render::Renderer::create({64});
    REQUIRE_MESSAGE(renderer.ok(), renderer.error().describe());
    const auto sun = renderer->add_mesh(orrery::geometry::sphere(0.5f, 32, 16), "sun");
    orrery::render::FrameInput frame;
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 6), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f);
    orrery::render::Material material;
    material.diffuse = glm::vec3(0.0f);
    material.ambient = glm::vec3(0.0f);
    material.emissive = {8.0f, 5.0f, 1.5f};
    frame.draws.push_back({sun, glm::mat4(1.0f), material});
    frame.clear_color = {0.01f, 0.01f, 0.03f, 1.0f};
    REQUIRE(renderer->render(frame, {}, gl.hdr).ok());

    Settings s;
    // The default 6 levels are meant for 720p (the last level is 1/64 of the size); on 128 px
    // they spread over the whole image, so use the reach they have at 512 px.
    s.chain_levels = 4;
    s.bloom = BloomMode::Off;
    const orrery::render::Image plain = gl.apply8(s);
    (void)orrery::testing::write_png(plain, ORRERY_TEST_OUTPUT_DIR "/sun_off.png");
    for (const BloomMode mode : {BloomMode::Chain, BloomMode::PingPong}) {
        CAPTURE(to_string(mode));
        s.bloom = mode;
        const orrery::render::Image glow = gl.apply8(s);
        (void)orrery::testing::write_png(glow, std::string(ORRERY_TEST_OUTPUT_DIR) + "/sun_" +
                                                   std::string(to_string(mode)) + ".png");
        // The sphere's radius on screen: 0.5 / (6 tan(22.5 deg)) of the half-height = ~0.20,
        // ~13 px. Just outside it, bloom adds light; far away, much less.
        const auto near_edge = [&](const orrery::render::Image& image) {
            return image.at(size / 2 + 16, size / 2).r;
        };
        const int halo = near_edge(glow) - near_edge(plain);
        CHECK(halo > 20);
        // The halo falls off: a corner (even reached by a 6-level chain on 128 px) gains far less.
        CHECK(glow.at(2, 2).r - plain.at(2, 2).r < halo / 4);
        // Inside, the sun is brighter still (scene + bloom) but never wraps around.
        CHECK(glow.at(size / 2, size / 2).r >= plain.at(size / 2, size / 2).r);
    }
}
