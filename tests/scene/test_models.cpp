// load_models(): every model file read once, every failure reported with the scene's line.
#include <orrery/scene/models.hpp>

#include <doctest/doctest.h>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

#include "helpers.hpp"

using namespace orrery::scene;

TEST_CASE("load_models: one mesh per distinct file, in table order") {
    const auto dir = test::scratch_dir("models-good");
    const auto box = orrery::geometry::box(2.0F, 3);
    const auto plane = orrery::geometry::plane(2.0F, 3);
    REQUIRE(orrery::geometry::write_model(box, dir / "box.3d").ok());
    REQUIRE(orrery::geometry::write_model(plane, dir / "plane.obj").ok());
    const auto report = parse_scene(test::scene_text("<models>\n<model file=\"plane.obj\"/>\n"
                                                     "<model file=\"box.3d\"/>\n"
                                                     "<model file=\"plane.obj\"/>\n</models>\n"),
                                    dir / "scene.xml");
    REQUIRE(report.ok());
    const ModelLoad loaded = load_models(*report.scene);
    CHECK(loaded.ok());
    REQUIRE(loaded.models.size() == 2);
    CHECK(loaded.models[0].mesh.triangle_count() == plane.triangle_count());
    CHECK(loaded.models[1].mesh == box); // the .3d format round-trips exactly
}

TEST_CASE("load_models: every broken model is reported at its first use") {
    const auto dir = test::scratch_dir("models-bad");
    test::write_text(dir / "broken.3d", "this is not a model\n");
    test::touch(dir / "empty.3d");
    REQUIRE(orrery::geometry::write_model(orrery::geometry::box(1.0F, 1), dir / "box.3d").ok());
    const auto report = parse_scene(test::scene_text("<models>\n"
                                                     "<model file=\"broken.3d\"/>\n" // line 9
                                                     "<model file=\"box.3d\"/>\n"
                                                     "<model file=\"empty.3d\"/>\n" // line 11
                                                     "</models>\n"),
                                    dir / "scene.xml");
    REQUIRE(report.ok());
    const ModelLoad loaded = load_models(*report.scene);
    REQUIRE(loaded.errors.size() == 2);
    CHECK(loaded.errors[0].line == 9);
    CHECK(loaded.errors[0].file == (dir / "scene.xml").string());
    CHECK(loaded.errors[0].message.find("cannot load model 'broken.3d': ") == 0);
    CHECK(loaded.errors[0].message.find("broken.3d:1") != std::string::npos); // reader's line
    CHECK(loaded.errors[1].line == 11);
    CHECK(loaded.models[1].mesh.triangle_count() == 12);
    CHECK(loaded.models[0].mesh.positions.empty());
}
