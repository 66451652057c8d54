// Golden images of small scenes of our own, 128 px. Each comparison passes when
//   max channel difference <= 48, mean channel difference <= 0.5 (of 255) and at most 0.5 % of
//   the pixels differ by more than 16.
// Why: on one Mesa version llvmpipe is deterministic and the difference is exactly 0. Across
// Mesa versions rasterisation and shader arithmetic move by a few units on edges and highlights
// (a handful of pixels by up to a few dozen levels); anything that changes lighting, geometry
// or a debug view changes thousands of pixels, far beyond 0.5 %.
// On failure, <name>.actual.png and <name>.diff.png (x4) are written under the build tree
// (build/<preset>/tests/render/render_gl_tests-output/golden/).
// Re-bless after an intended change:
//   ORRERY_BLESS=1 ctest --preset dev -R golden      (writes tests/render/golden/*.png)
// then look at the new images before committing them.

#include "gl_fixture.hpp"
#include <orrery/testing/golden.hpp>

#include <cstdlib>
#include <filesystem>

#include <orrery/geometry/primitives.hpp>
#include <orrery/render/color.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::render::testing;
using namespace orrery::testing;

namespace {

constexpr int golden_size = 128;

void check_golden(const Image& actual, const std::string& name) {
    orrery::testing::check_golden(
        actual, std::filesystem::path(ORRERY_SOURCE_DIR) / "tests/render/golden" / (name + ".png"),
        {.max = 48, .mean = 0.5, .over_16 = 0.005},
        std::filesystem::path(ORRERY_TEST_OUTPUT_DIR) / "golden");
}

Camera look(glm::vec3 eye, glm::vec3 at = glm::vec3(0.0f)) {
    Camera camera;
    camera.view = glm::lookAt(eye, at, glm::vec3(0, 1, 0));
    camera.projection = glm::perspective(glm::radians(55.0f), 1.0f, 0.5f, 50.0f);
    return camera;
}

Material colour(glm::vec3 display_diffuse, glm::vec3 specular = glm::vec3(0.0f),
                float shininess = 0.0f) {
    Material m;
    m.diffuse = srgb_to_linear(display_diffuse);
    m.ambient = m.diffuse * 0.08f;
    m.specular = specular;
    m.shininess = shininess;
    return m;
}

struct Meshes {
    MeshId plane, box, sphere, cone, torus;
};
Meshes add_meshes(Renderer& renderer) {
    return {renderer.add_mesh(geometry::plane(6.0f, 6), "plane"),
            renderer.add_mesh(geometry::box(1.0f, 2), "box"),
            renderer.add_mesh(geometry::sphere(0.6f, 24, 16), "sphere"),
            renderer.add_mesh(geometry::cone(0.5f, 1.2f, 16, 4), "cone"),
            renderer.add_mesh(geometry::torus(0.3f, 0.7f, 24, 12), "torus")};
}

glm::mat4 at(glm::vec3 p) {
    return glm::translate(glm::mat4(1.0f), p);
}

// A small table-top: plane, box, sphere, cone, torus under a point, a directional and a spot
// light, with specular highlights.
FrameInput still_life(const Meshes& m) {
    FrameInput frame;
    frame.camera = look({3.0f, 3.2f, 4.2f}, {0.0f, 0.3f, 0.0f});
    frame.ambient_light = glm::vec3(1.0f);
    frame.point_lights.push_back(
        {{-2, 2.5f, 1}, {{0, 0, 0}, {0.9f, 0.8f, 0.7f}, {1, 1, 1}}, {1, 0.1f, 0.02f}});
    frame.directional_lights.push_back({{1, 2, 0.5f}, {{0, 0, 0}, {0.25f, 0.3f, 0.4f}, {0, 0, 0}}});
    SpotLight spot;
    spot.position = {1.5f, 3.0f, 1.5f};
    spot.direction = {-1.5f, -3.0f, -1.5f};
    spot.inner_cutoff = 12.0f;
    spot.outer_cutoff = 20.0f;
    spot.colors.diffuse = {1.0f, 0.6f, 0.3f};
    frame.spot_lights.push_back(spot);
    frame.draws.push_back({m.plane, glm::mat4(1.0f), colour({0.75f, 0.75f, 0.7f})});
    frame.draws.push_back(
        {m.box, at({-1.2f, 0.5f, -0.8f}), colour({0.2f, 0.45f, 0.8f}, glm::vec3(0.5f), 32)});
    frame.draws.push_back(
        {m.sphere, at({0.3f, 0.6f, 0.2f}), colour({0.85f, 0.2f, 0.15f}, glm::vec3(1.0f), 64)});
    frame.draws.push_back({m.cone, at({1.3f, 0.0f, -0.9f}), colour({0.2f, 0.7f, 0.3f})});
    Material glowing = colour({0.1f, 0.1f, 0.1f});
    glowing.emissive = {0.6f, 0.45f, 0.05f};
    frame.draws.push_back({m.torus, at({-0.6f, 0.1f, 1.3f}), glowing});
    return frame;
}

} // namespace

TEST_CASE("golden: lit still life (point, directional, spot, specular, emissive)") {
    GlFixture gl(golden_size);
    const Meshes meshes = add_meshes(gl.renderer);
    check_golden(gl.render_image(still_life(meshes)), "still_life");
}

TEST_CASE("golden: wireframe with axes and a closed path") {
    GlFixture gl(golden_size);
    const Meshes meshes = add_meshes(gl.renderer);
    FrameInput frame = still_life(meshes);
    Path path;
    for (int i = 0; i < 48; ++i) {
        const float a = glm::two_pi<float>() * float(i) / 48.0f;
        path.points.push_back(
            {2.2f * std::cos(a), 0.8f + 0.3f * std::sin(3.0f * a), 2.2f * std::sin(a)});
    }
    frame.paths.push_back(path);
    ViewOptions view;
    view.wireframe = true;
    view.axes = true;
    view.paths = true;
    check_golden(gl.render_image(frame, view), "wireframe_axes_path");
}

TEST_CASE("golden: textured sphere and box (sRGB texture array, mipmaps)") {
    GlFixture gl(golden_size, RendererOptions{64});
    const Meshes meshes = add_meshes(gl.renderer);
    // An 8x8 checker with coloured squares, and a gradient: two layers.
    Image checker(64, 64);
    Image gradient(32, 16);
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const bool odd = ((x / 8) + (y / 8)) % 2 == 1;
            checker.set(x, y,
                        odd ? Image::Pixel{230, 200, 40, 255} : Image::Pixel{30, 60, 160, 255});
        }
    }
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 32; ++x) {
            gradient.set(
                x, y,
                {static_cast<std::uint8_t>(x * 8), static_cast<std::uint8_t>(y * 16), 128, 255});
        }
    }
    const int checker_layer = gl.renderer.add_texture(checker, "checker");
    const int gradient_layer = gl.renderer.add_texture(gradient, "gradient");
    FrameInput frame;
    frame.camera = look({0.0f, 1.2f, 3.0f}, {0.0f, 0.3f, 0.0f});
    frame.point_lights.push_back({{1, 3, 3}, {}, {}});
    Material white = colour({1, 1, 1});
    white.texture_layer = checker_layer;
    frame.draws.push_back({meshes.sphere, at({-0.7f, 0.4f, 0.0f}), white});
    white.texture_layer = gradient_layer;
    frame.draws.push_back(
        {meshes.box, glm::rotate(at({0.8f, 0.4f, 0.0f}), 0.6f, glm::vec3(0, 1, 0)), white});
    white.texture_layer = checker_layer;
    frame.draws.push_back({meshes.plane, glm::mat4(1.0f), white});
    check_golden(gl.render_image(frame), "textured");
}

TEST_CASE("golden: explode and the normals view") {
    GlFixture gl(golden_size);
    const Meshes meshes = add_meshes(gl.renderer);
    FrameInput frame;
    frame.camera = look({1.6f, 1.2f, 2.2f});
    frame.directional_lights.push_back({{1, 1, 1}, {}});
    frame.draws.push_back({meshes.sphere, glm::mat4(1.0f), colour({0.8f, 0.5f, 0.3f})});
    ViewOptions view;
    view.explode = 0.15f;
    view.normals = true;
    view.normal_length = 0.25f;
    check_golden(gl.render_image(frame, view), "explode_normals");
}
