// A model file's materials in a scene (stage::load_scene_report): one part per material group,
// each part its own mesh, the MTL's colours and its map_Kd texture (relative to the .mtl) joining
// the scene's texture table, and every broken piece reported at the <model>'s line.
#include <orrery/stage/loaded_scene.hpp>

#include <doctest/doctest.h>

#include <string>

#include <orrery/stage/frame_builder.hpp>

#include "model_files.hpp"

using namespace orrery;
using namespace orrery::stage;
using namespace orrery::stage::testing;

TEST_CASE("an OBJ with an MTL loads as one part per material, its map_Kd a scene texture") {
    const auto dir = scratch_dir("obj_materials");
    write_two_part_obj(dir);
    write_text(
        dir / "scene.xml",
        lit_scene_text("      <model file=\"two.obj\"/>\n"
                       "      <model file=\"two.obj\"><texture file=\"white.png\"/></model>\n"));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    REQUIRE(loaded->models.size() == 1);
    REQUIRE(loaded->models[0].parts.size() == 2);
    REQUIRE(loaded->meshes.size() == 2);
    const ModelPart& glow = loaded->models[0].parts[0];
    const ModelPart& painted = loaded->models[0].parts[1];
    CHECK(glow.mesh == 0);
    CHECK(painted.mesh == 1);
    // Each part is a mesh of its own with only its vertices: a quad, 4 vertices, 2 triangles.
    CHECK(loaded->meshes[0].positions.size() == 4);
    CHECK(loaded->meshes[1].triangle_count() == 2);
    CHECK(loaded->meshes[1].positions[0].x == doctest::Approx(0.5));
    CHECK(glow.material.name == "glow");
    CHECK(glow.material.emissive == glm::vec3(1, 0, 0));
    CHECK(glow.material.shininess == 250.0f);
    CHECK_FALSE(glow.texture);
    // The XML's white.png is texture 0; the MTL's green.png joins the table after it, at the line
    // of the model's first use (line 12 of lit_scene_text()).
    REQUIRE(loaded->scene.textures.size() == 2);
    REQUIRE(painted.texture == 1U);
    CHECK(loaded->scene.textures[1].file == "mat/tex/green.png");
    CHECK(loaded->scene.textures[1].line == 12);
    CHECK(loaded->textures[1].at(0, 0) == render::Image::Pixel{0, 255, 0, 255});
}

TEST_CASE("the frame builder draws each part with the file's material unless the XML gives one") {
    const auto dir = scratch_dir("obj_override");
    write_two_part_obj(dir);
    write_text(
        dir / "scene.xml",
        lit_scene_text("      <model file=\"two.obj\"/>\n"
                       "      <model file=\"two.obj\"><color><emissive R=\"0\" G=\"0\" "
                       "B=\"255\"/></color></model>\n"
                       "      <model file=\"two.obj\"><texture file=\"white.png\"/></model>\n"));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    const std::vector<int> layers{10, 11}; // white.png, green.png
    render::FrameInput input;
    build_frame_input(scene::evaluate(loaded->scene, 0.0), loaded->models, layers, {}, input);
    REQUIRE(input.draws.size() == 6); // three models of two parts
    // The file's own: emissive red, no texture; emissive white with green.png.
    CHECK(input.draws[0].material.emissive == glm::vec3(1, 0, 0));
    CHECK(input.draws[0].material.texture_layer == -1);
    CHECK(input.draws[1].mesh == 1);
    CHECK(input.draws[1].material.texture_layer == 11);
    // <color>: both parts get the XML's material (emissive blue, the default ambient), the file's
    // texture stays.
    for (std::size_t k : {2U, 3U}) {
        CHECK(input.draws[k].material.emissive == glm::vec3(0, 0, 1));
        CHECK(input.draws[k].material.ambient.r ==
              doctest::Approx(scene_color_to_linear(glm::vec3(50.0f / 255.0f)).r));
    }
    CHECK(input.draws[3].material.texture_layer == 11);
    // <texture>: the file's materials, the XML's texture on both parts.
    CHECK(input.draws[4].material.emissive == glm::vec3(1, 0, 0));
    CHECK(input.draws[4].material.texture_layer == 10);
    CHECK(input.draws[5].material.texture_layer == 10);
    // Textures switched off: none at all.
    build_frame_input(scene::evaluate(loaded->scene, 0.0), loaded->models, layers,
                      {.textures = false}, input);
    CHECK(input.draws[1].material.texture_layer == -1);
}

TEST_CASE("a model's broken material files are errors at the <model>'s line") {
    const auto dir = scratch_dir("obj_broken_materials");
    write_two_part_obj(dir);
    std::filesystem::remove(dir / "mat/tex/green.png");
    write_text(dir / "nomtl.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 0 -1\nf 1 2 3\n");
    write_text(dir / "scene.xml", lit_scene_text("      <model file=\"two.obj\"/>\n"
                                                 "      <model file=\"nomtl.obj\"/>\n"));
    const LoadReport report = load_scene_report(dir / "scene.xml");
    REQUIRE(report.errors.size() == 2);
    const std::string scene_file = (dir / "scene.xml").string();
    // The missing map_Kd image, named with the model that wants it.
    CHECK(report.errors[0].file == scene_file);
    CHECK(report.errors[0].line == 12);
    CHECK(report.errors[0].message.find("texture 'mat/tex/green.png' of model 'two.obj'") == 0);
    // The missing .mtl: the OBJ reader's error at its mtllib line.
    CHECK(report.errors[1].line == 13);
    CHECK(report.errors[1].message.find("cannot load model 'nomtl.obj'") == 0);
    CHECK(report.errors[1].message.find("nomtl.obj:1") != std::string::npos);
    CHECK(report.errors[1].message.find("missing.mtl") != std::string::npos);
}

TEST_CASE("what a model file has that is not drawn is a warning at the <model>'s line") {
    const auto dir = scratch_dir("obj_warnings");
    write_text(dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 0 -1\nusemtl nowhere\nf 1 2 3\n");
    write_text(dir / "scene.xml", lit_scene_text("      <model file=\"m.obj\"/>\n"));
    const LoadReport report = load_scene_report(dir / "scene.xml");
    REQUIRE(report.ok());
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0].line == 12);
    CHECK(report.warnings[0].message.find("model 'm.obj': ") == 0);
    CHECK(report.warnings[0].message.find("nowhere") != std::string::npos);
}

TEST_CASE("map_Kd -s and -o reach the part's texture coordinates") {
    const auto dir = scratch_dir("obj_uv_transform");
    write_two_part_obj(dir);
    write_text(dir / "mat/two.mtl", "newmtl glow\nKe 1 0 0\n"
                                    "newmtl painted\nmap_Kd -s 2 3 -o 0.5 0.25 tex/green.png\n");
    write_text(dir / "scene.xml", lit_scene_text("      <model file=\"two.obj\"/>\n"));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    // The painted quad's corners have vt (0 0) (1 0) (1 1) (0 1): scaled by (2, 3), offset by
    // (0.5, 0.25). The glow part, without a texture, keeps its own.
    const auto& uvs = loaded->meshes.at(1).uvs;
    REQUIRE(uvs.size() == 4);
    CHECK(uvs[0] == glm::vec2(0.5f, 0.25f));
    CHECK(uvs[2] == glm::vec2(2.5f, 3.25f));
    CHECK(loaded->meshes.at(0).uvs[2] == glm::vec2(1.0f, 1.0f));
}
