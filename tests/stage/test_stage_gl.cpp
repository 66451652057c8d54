// stage::Stage and OffscreenRenderer under OSMesa: the one frame loop draws the scene from its own
// camera or an interactive pose through the same conversion, resizes, presents plainly or through
// postfx, and a light's colour reaches the shader the way a material's does.
#include <orrery/stage/offscreen.hpp>

#include <doctest/doctest.h>

#include <glm/geometric.hpp>

#include <orrery/render/color.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/stage/stage.hpp>

#include "scene_files.hpp"

using namespace orrery;
using namespace orrery::stage;
using namespace orrery::stage::testing;
using render::Image;

namespace {

render::HeadlessContext make_context() {
    auto context = render::HeadlessContext::create(64, 64);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    return std::move(context).value();
}

LoadedScene load(const std::filesystem::path& xml) {
    REQUIRE_MESSAGE(!xml.empty(), "this build has no window test scene (it needs the generator)");
    auto loaded = load_scene(xml);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    return std::move(loaded).value();
}

Image draw(const LoadedScene& scene, const FrameRequest& request, int w, int h) {
    auto image = render_offscreen(scene, request, w, h);
    REQUIRE_MESSAGE(image.ok(), image.error().describe());
    return std::move(image).value();
}

// The window scene's red sphere: world (2, 0, 0) seen from z = 5 with a 60 degree vertical field
// of view on 640 x 480 lands at column 320 + 2 / (5 tan 30 deg * 4/3) * 320 = 486, row 240.
constexpr int sphere_x = 486;
constexpr int sphere_y = 240;

bool red(Image::Pixel p) {
    return p.r >= 250 && p.g <= 5 && p.b <= 5;
}

} // namespace

TEST_CASE("the stage draws the scene from its own camera, the same pose given explicitly is the "
          "same picture") {
    const auto context = make_context();
    const LoadedScene scene = load(ORRERY_WINDOW_SCENE);
    const Image own = draw(scene, {.time = 1.5, .post = std::nullopt}, 640, 480);
    CHECK(red(own.at(sphere_x, sphere_y)));
    CHECK(own.at(630, 470) == Image::Pixel{0, 0, 0, 255});
    const Image posed =
        draw(scene, {.time = 1.5, .camera = scene.scene.camera, .post = std::nullopt}, 640, 480);
    CHECK(posed == own);
}

TEST_CASE("an interactive pose moves the picture as the camera maths says") {
    const auto context = make_context();
    const LoadedScene scene = load(ORRERY_WINDOW_SCENE);
    scene::Camera pose = scene.scene.camera;
    pose.position = {2, 0, 5}; // straight in front of the red sphere
    pose.look_at = {2, 0, 0};
    const Image moved = draw(scene, {.camera = pose, .post = std::nullopt}, 640, 480);
    CHECK(red(moved.at(320, 240)));
    CHECK_FALSE(red(moved.at(sphere_x, sphere_y)));
}

TEST_CASE("a resized stage draws at the new size with the projection of the new shape") {
    const auto context = make_context();
    const LoadedScene scene = load(ORRERY_WINDOW_SCENE);
    auto stage = Stage::create(scene, 640, 480);
    REQUIRE_MESSAGE(stage.ok(), stage.error().describe());
    REQUIRE(stage->resize(320, 240).ok());
    CHECK(stage->width() == 320);
    auto target = render::RenderTarget::create(
        {.width = 320, .height = 240, .colors = {render::ColorFormat::Rgba8}, .depth = false});
    REQUIRE(target.ok());
    REQUIRE(stage->draw({.post = std::nullopt}, target->framebuffer()).ok());
    const Image half = target->read_rgba8();
    CHECK(red(half.at(sphere_x / 2, sphere_y / 2)));
    CHECK(stage->frame().camera.aspect == doctest::Approx(320.0f / 240.0f));
    // A wide stage: same height, so the sphere keeps its row and its distance from the centre in
    // pixels (the vertical field of view is fixed), at a new aspect.
    REQUIRE(stage->resize(960, 480).ok());
    auto wide = render::RenderTarget::create(
        {.width = 960, .height = 480, .colors = {render::ColorFormat::Rgba8}, .depth = false});
    REQUIRE(wide.ok());
    REQUIRE(stage->draw({.post = std::nullopt}, wide->framebuffer()).ok());
    const Image wide_image = wide->read_rgba8();
    CHECK(red(wide_image.at(480 + (sphere_x - 320), sphere_y)));
}

TEST_CASE("the presenter: no post-processing equals postfx with everything off, bit for bit") {
    const auto context = make_context();
    const LoadedScene scene = load(ORRERY_WINDOW_SCENE);
    const Image plain = draw(scene, {.time = 1.5, .post = std::nullopt}, 160, 120);
    postfx::Settings off;
    off.bloom = postfx::BloomMode::Off;
    off.tone_mapper = postfx::ToneMapper::None;
    off.exposure = 1.0f;
    off.gamma = 0.0f;
    CHECK(draw(scene, {.time = 1.5, .post = off}, 160, 120) == plain);
    // The default post-processing tone-maps the emissive red (1 - e^-1, gamma 2.2: about 207).
    const Image defaults = draw(scene, {.time = 1.5}, 640, 480);
    const auto centre = defaults.at(sphere_x, sphere_y);
    CHECK(centre.r >= 180);
    CHECK(centre.r <= 245);
}

TEST_CASE("a light's colour and an emissive colour of the same 0-255 value give the same light") {
    const auto context = make_context();
    const auto dir = scratch_dir("same_light");
    write_models(dir);
    // A: a white, purely diffuse plane under a directional light of colour c from straight above:
    // c (linear) x 1 x cos 0. B: the same plane unlit, emitting c.
    write_text(dir / "lit.xml",
               scene_text("      <model file=\"plane.3d\"><color>\n"
                          "        <diffuse R=\"255\" G=\"255\" B=\"255\"/>\n"
                          "        <ambient R=\"0\" G=\"0\" B=\"0\"/>\n"
                          "      </color></model>\n",
                          "    <light type=\"directional\" dirx=\"0\" diry=\"1\" dirz=\"0\">\n"
                          "      <diffuse R=\"200\" G=\"90\" B=\"30\"/>\n"
                          "      <specular R=\"0\" G=\"0\" B=\"0\"/>\n"
                          "    </light>\n"));
    write_text(dir / "emissive.xml",
               scene_text("      <model file=\"plane.3d\"><color>\n"
                          "        <diffuse R=\"0\" G=\"0\" B=\"0\"/>\n"
                          "        <ambient R=\"0\" G=\"0\" B=\"0\"/>\n"
                          "        <emissive R=\"200\" G=\"90\" B=\"30\"/>\n"
                          "      </color></model>\n",
                          "    <light type=\"directional\" dirx=\"0\" diry=\"-1\" dirz=\"0\"/>\n"));
    const glm::vec3 expected = render::srgb_to_linear(glm::vec3(200, 90, 30) / 255.0f);
    for (const char* file : {"lit.xml", "emissive.xml"}) {
        CAPTURE(file);
        const LoadedScene scene = load(dir / file);
        auto stage = Stage::create(scene, 64, 64);
        REQUIRE_MESSAGE(stage.ok(), stage.error().describe());
        auto target = render::RenderTarget::create(
            {.width = 64, .height = 64, .colors = {render::ColorFormat::Rgba8}, .depth = false});
        REQUIRE(target.ok());
        REQUIRE(stage->draw({.post = std::nullopt}, target->framebuffer()).ok());
        const glm::vec4 hdr = stage->hdr_target().read_float()[32 * 64 + 32];
        // RGBA16F keeps 11 significant bits: a relative error below 2^-10.
        for (int c = 0; c < 3; ++c) {
            CHECK(hdr[c] == doctest::Approx(expected[c]).epsilon(1.0 / 1024));
        }
    }
}
