// <skybox>, Orrery's extension for the sky (docs/scene-format.md, "Sky"): one equirectangular
// image or six cube faces, resolved against the scene's folder and checked to exist; every misuse
// is an error at the element's line.
#include <orrery/scene/scene.hpp>

#include <string>

#include <doctest/doctest.h>

#include "helpers.hpp"

using namespace orrery::scene;
namespace fs = std::filesystem;

namespace {

// A scene whose line 7 is `skybox`, in a folder holding box.3d and the images a.png ... f.png.
LoadReport load_with(const std::string& skybox, const std::string& name) {
    const fs::path dir = test::scratch_dir("skybox_" + name);
    test::touch(dir / "box.3d");
    for (const char* image : {"a.png", "b.png", "c.png", "d.png", "e.png", "f.png"}) {
        test::touch(dir / image);
    }
    fs::create_directories(dir / "folder.png");
    test::write_text(
        dir / "scene.xml",
        test::scene_text("<models><model file=\"box.3d\"/></models>\n", skybox + "\n"));
    return load_scene_report(dir / "scene.xml");
}

} // namespace

TEST_CASE("a scene without <skybox> has none") {
    const LoadReport report = load_with("", "none");
    REQUIRE(report.ok());
    CHECK_FALSE(report.scene->skybox.has_value());
}

TEST_CASE("<skybox file> is one equirectangular image, resolved against the scene's folder") {
    const LoadReport report = load_with(R"(<skybox file="a.png" />)", "file");
    REQUIRE_MESSAGE(report.ok(), report.errors.front().describe());
    REQUIRE(report.scene->skybox.has_value());
    const Skybox& sky = *report.scene->skybox;
    CHECK(sky.line == 7);
    CHECK_FALSE(sky.cube());
    REQUIRE(sky.images.size() == 1);
    CHECK(sky.images[0].file == "a.png");
    CHECK(sky.images[0].path.filename() == "a.png");
    CHECK(sky.images[0].path.is_absolute() == report.scene->source.is_absolute());
}

TEST_CASE("<skybox> with six faces keeps them in GL's order +X -X +Y -Y +Z -Z") {
    // Attributes in another order than the faces: the order comes from the names.
    const LoadReport report = load_with(
        R"(<SkyBox back="f.png" front="e.png" bottom="d.png" top="c.png" left="b.png" Right="a.png"/>)",
        "cube");
    REQUIRE_MESSAGE(report.ok(), report.errors.front().describe());
    const Skybox& sky = *report.scene->skybox;
    CHECK(sky.cube());
    REQUIRE(sky.images.size() == 6);
    const char* expected[] = {"a.png", "b.png", "c.png", "d.png", "e.png", "f.png"};
    for (int i = 0; i < 6; ++i) {
        CHECK(sky.images[static_cast<std::size_t>(i)].file == expected[i]);
    }
}

TEST_CASE("misused <skybox> elements are errors at their line") {
    struct Bad {
        const char* name;
        std::string xml;
        const char* message;
        int line;
    };
    const Bad cases[] = {
        {"empty", "<skybox />", "needs 'file'", 7},
        {"both", R"(<skybox file="a.png" right="b.png" />)", "not both", 7},
        {"five faces",
         R"(<skybox right="a.png" left="b.png" top="c.png" bottom="d.png" front="e.png" />)",
         "missing 'back'", 7},
        {"one face", R"(<skybox top="c.png" />)", "missing 'right', 'left', 'bottom'", 7},
        {"missing file", R"(<skybox file="nowhere.png" />)", "skybox image 'nowhere.png' not found",
         7},
        {"missing face",
         R"(<skybox right="a.png" left="b.png" top="c.png" bottom="nope.png" )"
         R"(front="e.png" back="f.png" />)",
         "skybox face 'bottom' 'nope.png' not found", 7},
        {"a folder", R"(<skybox file="folder.png" />)", "is not a regular file", 7},
        {"typo", R"(<skybox fille="a.png" />)", "did you mean 'file'", 7},
        {"children", "<skybox file=\"a.png\">\n<stars/></skybox>", "stars", 8},
        {"twice", "<skybox file=\"a.png\"/>\n<skybox file=\"b.png\"/>", "second <skybox>", 8},
        {"misplaced", "<skyboxes file=\"a.png\"/>", "skybox", 7},
    };
    for (const Bad& bad : cases) {
        const LoadReport report = load_with(bad.xml, "bad");
        INFO(std::string(bad.name));
        REQUIRE_FALSE(report.ok());
        const auto& e = report.errors.front();
        INFO(e.describe());
        CHECK(e.message.find(bad.message) != std::string::npos);
        CHECK(e.line == bad.line);
        CHECK(e.file.find("scene.xml") != std::string::npos);
    }
}
