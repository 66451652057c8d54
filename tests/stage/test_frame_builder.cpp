// stage::build_frame_input(): from an evaluated scene to the renderer's input, with the one colour
// rule and the one camera conversion.
#include <orrery/stage/frame_builder.hpp>

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <orrery/render/color.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/stage/loaded_scene.hpp>

#include "scene_files.hpp"

using namespace orrery;
using namespace orrery::stage;
using namespace orrery::stage::testing;

namespace {

scene::Scene parse(const std::string& name, const std::string& text) {
    const auto dir = scratch_dir(name);
    write_models(dir);
    write_text(dir / "scene.xml", text);
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    return std::move(loaded->scene);
}

const char* coloured_light = "    <light type=\"point\" posx=\"0\" posy=\"3\" posz=\"0\">\n"
                             "      <diffuse R=\"128\" G=\"64\" B=\"32\"/>\n"
                             "      <specular R=\"10\" G=\"200\" B=\"255\"/>\n"
                             "      <ambient R=\"5\" G=\"6\" B=\"7\"/>\n"
                             "    </light>\n";
const char* coloured_model = "      <model file=\"plane.3d\"><color>\n"
                             "        <diffuse R=\"128\" G=\"64\" B=\"32\"/>\n"
                             "        <ambient R=\"5\" G=\"6\" B=\"7\"/>\n"
                             "        <specular R=\"10\" G=\"200\" B=\"255\"/>\n"
                             "        <emissive R=\"128\" G=\"64\" B=\"32\"/>\n"
                             "      </color></model>\n";

} // namespace

TEST_CASE("the colour rule: 0-255 display values to linear with the sRGB curve, 0 and 1 fixed") {
    CHECK(scene_color_to_linear(glm::vec3(0.0f)) == glm::vec3(0.0f));
    CHECK(scene_color_to_linear(glm::vec3(1.0f)) == glm::vec3(1.0f));
    // sRGB 128/255 = 0.50196 decodes to ((0.50196 + 0.055) / 1.055)^2.4 = 0.21586.
    CHECK(scene_color_to_linear(glm::vec3(128.0f / 255.0f)).x == doctest::Approx(0.21586f));
    // The linear segment near black: 10/255 / 12.92.
    CHECK(scene_color_to_linear(glm::vec3(10.0f / 255.0f)).y ==
          doctest::Approx(10.0f / 255.0f / 12.92f));
}

TEST_CASE("a light colour and a material colour of the same 0-255 value reach the renderer alike") {
    const scene::Scene s = parse("same_colour", scene_text(coloured_model, coloured_light));
    const scene::Frame frame = scene::evaluate(s, 0.0);
    render::FrameInput input;
    build_frame_input(frame, {}, {}, input);
    REQUIRE(input.point_lights.size() == 1);
    REQUIRE(input.draws.size() == 1);
    const render::LightColors& light = input.point_lights[0].colors;
    const render::Material& material = input.draws[0].material;
    CHECK(light.diffuse == material.diffuse);
    CHECK(light.diffuse == material.emissive);
    CHECK(light.specular == material.specular);
    CHECK(light.ambient == material.ambient);
    // And that one way is the sRGB decode of the file's value, not the value itself.
    CHECK(light.diffuse.x == doctest::Approx(render::srgb_to_linear(128.0f / 255.0f)));
    CHECK(light.diffuse.x < 0.25f);
}

TEST_CASE("the renderer's camera is the frame's, whichever camera made it") {
    const scene::Scene s = parse("camera", scene_text(coloured_model, coloured_light));
    scene::Frame frame = scene::evaluate(s, 0.0, {.aspect = 2.0f});
    render::FrameInput input;
    build_frame_input(frame, {}, {}, input);
    CHECK(input.camera.view ==
          glm::lookAt(glm::vec3(0, 5, 0.001f), glm::vec3(0), glm::vec3(0, 1, 0)));
    CHECK(input.camera.projection == glm::perspective(glm::radians(90.0f), 2.0f, 1.0f, 100.0f));
    // An interactive pose goes through the same conversion.
    scene::Camera pose = s.camera;
    pose.position = {3, 4, 5};
    pose.fov_degrees = 40.0f;
    frame.camera = scene::camera_frame(pose, 2.0f);
    build_frame_input(frame, {}, {}, input);
    CHECK(input.camera.view == glm::lookAt(glm::vec3(3, 4, 5), glm::vec3(0), glm::vec3(0, 1, 0)));
    CHECK(input.camera.projection == glm::perspective(glm::radians(40.0f), 2.0f, 1.0f, 100.0f));
}

TEST_CASE("switches: lights off leave the others, textures off clear every layer") {
    const auto dir = scratch_dir("switches");
    write_models(dir);
    std::ofstream(dir / "t.ppm", std::ios::binary) << "P6\n1 1\n255\n\xff\xff\xff";
    write_text(
        dir / "scene.xml",
        scene_text("      <model file=\"plane.3d\"><texture file=\"t.ppm\"/></model>\n"
                   "      <model file=\"sphere.3d\"/>\n",
                   std::string(coloured_light) +
                       "    <light type=\"directional\" dirx=\"0\" diry=\"1\" dirz=\"0\"/>\n"));
    auto loaded = load_scene(dir / "scene.xml");
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    const scene::Frame frame = scene::evaluate(loaded->scene, 0.0);
    render::FrameInput input;
    build_frame_input(frame, {7}, {}, input);
    CHECK(input.point_lights.size() == 1);
    CHECK(input.directional_lights.size() == 1);
    CHECK(input.draws[0].material.texture_layer == 7);
    CHECK(input.draws[1].material.texture_layer == -1);
    build_frame_input(frame, {7}, {.textures = false, .lights_enabled = {false}}, input);
    CHECK(input.point_lights.empty());
    CHECK(input.directional_lights.size() == 1);
    CHECK(input.draws[0].material.texture_layer == -1);
}

TEST_CASE("an unlit scene gets no light and no global ambient, and starts as wireframe") {
    const scene::Scene s = parse("unlit", scene_text(coloured_model));
    CHECK_FALSE(s.lit);
    render::FrameInput input;
    build_frame_input(scene::evaluate(s, 0.0), {}, {}, input);
    CHECK(input.ambient_light == glm::vec3(0.0f));
    CHECK(input.point_lights.empty());
    CHECK(default_view(s).wireframe);
    const scene::Scene lit = parse("lit", scene_text(coloured_model, coloured_light));
    build_frame_input(scene::evaluate(lit, 0.0), {}, {}, input);
    CHECK(input.ambient_light == glm::vec3(1.0f));
    CHECK_FALSE(default_view(lit).wireframe);
}

TEST_CASE("shadows=\"true\" reaches the renderer's light, and the per-light switch drops it") {
    const scene::Scene s =
        parse("shadow_switches",
              scene_text("      <model file=\"plane.3d\"/>\n",
                         "    <light type=\"point\" posx=\"0\" posy=\"3\" posz=\"0\" "
                         "shadows=\"true\"/>\n"
                         "    <light type=\"directional\" dirx=\"0\" diry=\"1\" dirz=\"0\"/>\n"
                         "    <light type=\"spot\" posx=\"0\" posy=\"3\" posz=\"0\" dirx=\"0\" "
                         "diry=\"-1\" dirz=\"0\" cutoff=\"20\" shadows=\"True\"/>\n"));
    REQUIRE(s.lights.size() == 3);
    CHECK(s.lights[0].shadows);
    CHECK_FALSE(s.lights[1].shadows);
    CHECK(s.lights[2].shadows);
    const scene::Frame frame = scene::evaluate(s, 0.0);
    render::FrameInput input;
    build_frame_input(frame, {}, {}, input);
    CHECK(input.point_lights[0].shadows);
    CHECK_FALSE(input.directional_lights[0].shadows);
    CHECK(input.spot_lights[0].shadows);
    build_frame_input(frame, {}, {.shadows_enabled = {true, true, false}}, input);
    CHECK(input.point_lights[0].shadows);
    CHECK_FALSE(input.spot_lights[0].shadows);
}
