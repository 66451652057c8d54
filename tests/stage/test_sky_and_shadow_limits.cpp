// Loading a scene's <skybox> images (decoded; cube faces square and of one size; a bad image is an
// error at the <skybox> line) and the shadow-map limits --check applies.
#include <orrery/stage/loaded_scene.hpp>

#include <doctest/doctest.h>

#include <string>

#include <orrery/render/renderer.hpp>
#include <orrery/stage/image_file.hpp>

#include "scene_files.hpp"

using namespace orrery;
using namespace orrery::stage;
using namespace orrery::stage::testing;

namespace {

render::Image filled(int w, int h, std::uint8_t v) {
    render::Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            image.set(x, y, {v, static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y), 255});
        }
    }
    return image;
}

// A scene with `skybox` on line 9 (after the camera), in a folder with the models.
std::filesystem::path sky_scene(const std::string& name, const std::string& skybox) {
    const auto dir = scratch_dir(name);
    write_models(dir);
    std::string text = scene_text("      <model file=\"plane.3d\"/>\n");
    const std::string camera_end = "  </camera>\n";
    text.insert(text.find(camera_end) + camera_end.size(), "  " + skybox + "\n");
    write_text(dir / "scene.xml", text);
    return dir;
}

const std::string six = R"(<skybox right="px.png" left="nx.png" top="py.png" bottom="ny.png" )"
                        R"(front="pz.png" back="nz.png"/>)";

void write_faces(const std::filesystem::path& dir, int side) {
    std::uint8_t v = 10;
    for (const char* face : {"px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"}) {
        REQUIRE(write_png(filled(side, side, v), dir / face).ok());
        v = static_cast<std::uint8_t>(v + 40);
    }
}

} // namespace

TEST_CASE("an equirectangular sky and a cube sky load decoded, in face order") {
    {
        const auto dir = sky_scene("sky_equirect", R"(<skybox file="stars.png"/>)");
        REQUIRE(write_png(filled(16, 8, 77), dir / "stars.png").ok());
        auto loaded = load_scene(dir / "scene.xml");
        REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
        REQUIRE(loaded->sky.size() == 1);
        CHECK(loaded->sky[0].width == 16);
        CHECK(loaded->sky[0].height == 8);
        CHECK(loaded->sky[0].at(0, 0).r == 77);
    }
    {
        const auto dir = sky_scene("sky_cube", six);
        write_faces(dir, 8);
        auto loaded = load_scene(dir / "scene.xml");
        REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
        REQUIRE(loaded->sky.size() == 6);
        for (std::size_t i = 0; i < 6; ++i) {
            CHECK(loaded->sky[i].at(0, 0).r == 10 + 40 * i);
        }
    }
    {
        const auto dir = sky_scene("sky_none", "");
        auto loaded = load_scene(dir / "scene.xml");
        REQUIRE(loaded.ok());
        CHECK(loaded->sky.empty());
    }
}

TEST_CASE("a sky image that does not decode, and faces of different sizes, are file:line errors") {
    {
        const auto dir = sky_scene("sky_bad_image", R"(<skybox file="stars.png"/>)");
        write_text(dir / "stars.png", "not a PNG at all");
        const LoadReport report = load_scene_report(dir / "scene.xml");
        REQUIRE(report.errors.size() == 1);
        const Error& e = report.errors.front();
        CHECK(e.line == 9);
        CHECK(e.file.find("scene.xml") != std::string::npos);
        CHECK(e.message.find("skybox image 'stars.png'") != std::string::npos);
    }
    {
        const auto dir = sky_scene("sky_unequal", six);
        write_faces(dir, 8);
        REQUIRE(write_png(filled(4, 4, 0), dir / "ny.png").ok());
        const LoadReport report = load_scene_report(dir / "scene.xml");
        REQUIRE(report.errors.size() == 1);
        CHECK(report.errors.front().line == 9);
        CHECK(report.errors.front().message.find("'ny.png' is 4x4") != std::string::npos);
    }
    {
        const auto dir = sky_scene("sky_not_square", R"(<skybox right="px.png" left="nx.png" )"
                                                     R"(top="py.png" bottom="ny.png" )"
                                                     R"(front="pz.png" back="nz.png"/>)");
        write_faces(dir, 8);
        REQUIRE(write_png(filled(8, 6, 0), dir / "px.png").ok());
        const LoadReport report = load_scene_report(dir / "scene.xml");
        REQUIRE(report.errors.size() == 1);
        CHECK(report.errors.front().message.find("square") != std::string::npos);
    }
}

TEST_CASE("more shadowed lights of a kind than shadow maps: an error at the first one over") {
    const auto dir = scratch_dir("shadow_limits");
    write_models(dir);
    std::string lights;
    // Lines 10 onwards: four shadowed point lights (fine), a shadowed spot (fine: its own
    // limit), then a fifth shadowed point light, the first over the limit.
    for (int i = 0; i < render::max_shadow_maps; ++i) {
        lights += "    <light type=\"point\" posx=\"0\" posy=\"1\" posz=\"0\" shadows=\"true\"/>\n";
    }
    lights += "    <light type=\"spot\" posx=\"0\" posy=\"1\" posz=\"0\" dirx=\"0\" diry=\"-1\" "
              "dirz=\"0\" cutoff=\"30\" shadows=\"true\"/>\n";
    lights += "    <light type=\"point\" posx=\"1\" posy=\"1\" posz=\"0\" shadows=\"false\"/>\n";
    lights += "    <light type=\"point\" posx=\"0\" posy=\"2\" posz=\"0\" shadows=\"TRUE\"/>\n";
    write_text(dir / "scene.xml", scene_text("      <model file=\"plane.3d\"/>\n", lights));
    const LoadReport report = load_scene_report(dir / "scene.xml");
    REQUIRE(report.errors.size() == 1);
    const Error& e = report.errors.front();
    CHECK(e.line == 10 + render::max_shadow_maps + 2);
    CHECK(e.message.find("cast shadows") != std::string::npos);

    // The attribute itself: true/false in any case, anything else an error at its line.
    write_text(dir / "bad.xml",
               scene_text("      <model file=\"plane.3d\"/>\n",
                          "    <light type=\"directional\" dirx=\"0\" diry=\"1\" dirz=\"0\" "
                          "shadows=\"yes\"/>\n"));
    const LoadReport bad = load_scene_report(dir / "bad.xml");
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.errors.front().line == 10);
    CHECK(bad.errors.front().message.find("'shadows'") != std::string::npos);
}
