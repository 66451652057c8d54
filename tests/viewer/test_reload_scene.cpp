// F5's logic with the real scene loader: a scene file broken on disk keeps the last good scene.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <orrery/stage/loaded_scene.hpp>
#include <orrery/viewer/reloadable.hpp>

namespace fs = std::filesystem;
using orrery::stage::LoadedScene;
using orrery::viewer::Reloadable;

TEST_CASE("reloading a broken scene keeps the last good one and names the file and line") {
    // A copy of the window test's scene next to its model, which this test may overwrite.
    const fs::path source = ORRERY_WINDOW_SCENE;
    const fs::path folder = fs::path(ORRERY_TEST_OUTPUT_DIR) / "reload";
    fs::create_directories(folder);
    fs::copy_file(source.parent_path() / "sphere.3d", folder / "sphere.3d",
                  fs::copy_options::overwrite_existing);
    const fs::path xml = folder / "scene.xml";
    std::stringstream good;
    good << std::ifstream(source).rdbuf();
    std::ofstream(xml, std::ios::trunc) << good.str();

    auto opened = Reloadable<LoadedScene>::open(xml, orrery::stage::load_scene);
    REQUIRE_MESSAGE(opened.ok(), opened.error().describe());
    Reloadable<LoadedScene>& scene = *opened;
    REQUIRE(scene.value().scene.nodes.size() == 3);
    CHECK(scene.value().meshes.size() == 1);

    // Half-edited: the second group lost its closing tag (line 4 of this text is the broken one).
    std::ofstream(xml, std::ios::trunc)
        << "<world>\n  <camera><position x=\"0\" y=\"0\" z=\"5\"/><lookAt x=\"0\" y=\"0\" "
           "z=\"0\"/></camera>\n  <group>\n    <group>\n  </group>\n</world>\n";
    CHECK_FALSE(scene.reload());
    REQUIRE(scene.error().has_value());
    CHECK(scene.error()->file == xml.string());
    CHECK(scene.error()->line > 0);
    CHECK(scene.value().scene.nodes.size() == 3); // still the good scene
    CHECK(scene.generation() == 0);

    // A scene whose model is missing is also refused, at the model's line.
    std::string missing = good.str();
    missing.replace(missing.find("sphere.3d"), 9, "nowhere.3d");
    std::ofstream(xml, std::ios::trunc) << missing;
    CHECK_FALSE(scene.reload());
    REQUIRE(scene.error().has_value());
    CHECK(scene.error()->message.find("nowhere.3d") != std::string::npos);
    CHECK(scene.value().meshes.size() == 1);

    // Fixed again: the reload takes.
    std::ofstream(xml, std::ios::trunc) << good.str();
    CHECK(scene.reload());
    CHECK_FALSE(scene.error().has_value());
    CHECK(scene.generation() == 1);
}
