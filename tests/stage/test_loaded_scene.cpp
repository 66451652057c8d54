// stage::load_scene_report(): the scene, its models and its textures read and decoded, and the
// renderer's limits applied, each problem at its line (what `engine --check` prints).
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

render::Image checker(int size) {
    render::Image image(size, size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const std::uint8_t v = (x + y) % 2 == 0 ? 255 : 0;
            image.set(x, y, {v, v, v, 255});
        }
    }
    return image;
}

std::string lights_of(const std::string& kind, int n) {
    const std::string position = " posx=\"0\" posy=\"1\" posz=\"0\"";
    const std::string direction = " dirx=\"0\" diry=\"1\" dirz=\"0\"";
    const std::string attributes = kind == "point" ? position
                                   : kind == "directional"
                                       ? direction
                                       : position + direction + " cutoff=\"30\"";
    std::string out;
    for (int i = 0; i < n; ++i) {
        out += "    <light type=\"" + kind + "\"" + attributes + "/>\n";
    }
    return out;
}

} // namespace

TEST_CASE("a scene loads with its meshes and its textures decoded, in table order") {
    const auto dir = scratch_dir("loads");
    write_models(dir);
    REQUIRE(write_png(checker(4), dir / "a.png").ok());
    REQUIRE(write_png(checker(8), dir / "b.png").ok());
    write_text(dir / "scene.xml",
               scene_text("      <model file=\"plane.3d\"><texture file=\"b.png\"/></model>\n"
                          "      <model file=\"sphere.3d\"><texture file=\"a.png\"/></model>\n"
                          "      <model file=\"plane.3d\"><texture file=\"a.png\"/></model>\n"));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    REQUIRE(loaded->scene.models.size() == 2);
    REQUIRE(loaded->meshes.size() == 2);
    CHECK(loaded->meshes[0].positions.size() == 4); // plane, 1 division
    REQUIRE(loaded->textures.size() == 2);
    CHECK(loaded->scene.textures[0].file == "b.png");
    CHECK(loaded->textures[0].width == 8);
    CHECK(loaded->textures[1].width == 4);
    CHECK(loaded->textures[1] == checker(4));
}

TEST_CASE("every problem is reported at its line: a truncated texture, a bad model, a limit") {
    const auto dir = scratch_dir("problems");
    write_models(dir);
    REQUIRE(write_png(checker(32), dir / "whole.png").ok());
    {
        // Half a PNG: its header still reads, so a header-only check would pass it.
        std::ifstream in(dir / "whole.png", std::ios::binary);
        std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        write_text(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
    }
    write_text(dir / "broken.3d", "not a model\n");
    // Line 10 holds the first light, so the 17th point light is on line 26; the models follow
    // the 18 lights on lines 31 and 32.
    const std::string text =
        scene_text("      <model file=\"plane.3d\"><texture file=\"cut.png\"/></model>\n"
                   "      <model file=\"broken.3d\"/>\n",
                   lights_of("point", render::max_lights_per_kind + 2));
    write_text(dir / "scene.xml", text);
    const LoadReport report = load_scene_report(dir / "scene.xml");
    REQUIRE_FALSE(report.ok());
    CHECK_FALSE(report.scene.has_value());
    REQUIRE(report.errors.size() == 3);
    const std::string xml = (dir / "scene.xml").string();
    CHECK(report.errors[0].file == xml);
    CHECK(report.errors[0].line == 10 + render::max_lights_per_kind);
    CHECK(report.errors[0].message ==
          "more than 16 point lights: the renderer draws at most 16 of each kind");
    CHECK(report.errors[1].line == 31);
    CHECK(report.errors[1].message.find("texture 'cut.png'") == 0);
    CHECK(report.errors[1].message.find("cut.png: truncated PNG") != std::string::npos);
    CHECK(report.errors[2].line == 32);
    CHECK(report.errors[2].message.find("broken.3d") != std::string::npos);
    // load_scene() fails with the first of them.
    const auto first = load_scene(dir / "scene.xml");
    REQUIRE_FALSE(first.ok());
    CHECK(first.error() == report.errors[0]);
}

TEST_CASE("the per-kind light limit counts each kind on its own") {
    const auto dir = scratch_dir("limits");
    write_models(dir);
    const std::string lights = lights_of("point", render::max_lights_per_kind) +
                               lights_of("spot", render::max_lights_per_kind) +
                               lights_of("directional", render::max_lights_per_kind);
    write_text(dir / "full.xml", scene_text("      <model file=\"plane.3d\"/>\n", lights));
    const LoadReport full = load_scene_report(dir / "full.xml");
    CHECK_MESSAGE(full.ok(), (full.ok() ? "" : full.errors.front().describe()));
    write_text(dir / "over.xml",
               scene_text("      <model file=\"plane.3d\"/>\n", lights + lights_of("spot", 1)));
    const LoadReport over = load_scene_report(dir / "over.xml");
    REQUIRE(over.errors.size() == 1);
    CHECK(over.errors[0].line == 10 + 3 * render::max_lights_per_kind);
    CHECK(over.errors[0].message.find("more than 16 spot lights") == 0);
}
