// Level of detail in the renderer: a belt of small rocks and far planets draws coarser levels
// (counted in RenderStats, their shadows too), the picture stays within the bounds below of the
// full meshes' picture; a near object, the switch off, the course look and the wireframe view draw
// the full meshes.

#include "gl_fixture.hpp"

#include <cmath>

#include <orrery/geometry/primitives.hpp>
#include <orrery/render/lod.hpp>
#include <orrery/testing/image_compare.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::render::testing;

namespace {

constexpr int size = 192;

// 400 rocks (the demo's sphere 1 6 4) of radius 0.15 on a ring of radius 10 to 14 seen from 30
// units away and above (each rock 1-3 pixels across, as the demo's belt at 720p), two planets
// (sphere 1 48 24) of radius 1 and 0.5 in the ring, a point light at the centre casting shadows.
FrameInput belt(MeshId rock, MeshId planet) {
    FrameInput frame;
    frame.camera.view = glm::lookAt(glm::vec3(0, 14, 26), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(50.0f), 1.0f, 0.5f, 100.0f);
    frame.ambient_light = glm::vec3(0.1f);
    frame.point_lights.push_back({{0, 0, 0}, {}, {}, true});
    Material stone;
    stone.diffuse = {0.7f, 0.6f, 0.5f};
    stone.specular = glm::vec3(0.3f);
    stone.shininess = 20.0f;
    for (int i = 0; i < 400; ++i) {
        const float angle = 0.0157f * static_cast<float>(i * 7 % 400);
        const float radius = 10.0f + 4.0f * static_cast<float>(i * 13 % 97) / 97.0f;
        const glm::vec3 at(radius * std::cos(angle), 0.3f * std::sin(float(i)),
                           radius * std::sin(angle));
        glm::mat4 world = glm::translate(glm::mat4(1.0f), at);
        world = glm::rotate(world, float(i), glm::vec3(0.3f, 1.0f, 0.2f));
        frame.draws.push_back({rock, glm::scale(world, glm::vec3(0.15f)), stone});
    }
    frame.draws.push_back(
        {planet, glm::scale(glm::translate(glm::mat4(1.0f), {-8, 0, 3}), glm::vec3(1.0f)), stone});
    frame.draws.push_back(
        {planet, glm::scale(glm::translate(glm::mat4(1.0f), {6, 0, -5}), glm::vec3(0.5f)), stone});
    return frame;
}

} // namespace

TEST_CASE("level of detail: small objects draw coarser levels within the bounds of the picture") {
    GlFixture gl(size);
    const MeshId rock = gl.renderer.add_mesh(geometry::sphere(1.0f, 6, 4), "rock");
    const MeshId planet = gl.renderer.add_mesh(geometry::sphere(1.0f, 48, 24), "planet");
    const FrameInput frame = belt(rock, planet);
    ViewOptions off;
    const Image full = gl.render_image(frame, off);
    const RenderStats all = gl.renderer.stats();
    CHECK(all.lod_objects == 0);
    CHECK(all.lod_triangles_saved == 0);
    ViewOptions on;
    on.lod = true;
    on.impostor_pixels = 0.0f; // the triangle levels alone first
    const Image coarse = gl.render_image(frame, on);
    const RenderStats lod = gl.renderer.stats();
    // The far rocks and the planets (the near rocks are large enough for their full mesh).
    CHECK(lod.lod_objects > 100);
    CHECK(lod.impostors == 0);
    CHECK(lod.triangles + lod.lod_triangles_saved == all.triangles);
    CHECK(lod.triangles * 10 < all.triangles * 7);
    CHECK(lod.shadow_triangles < all.shadow_triangles); // the casters use the same levels
    // The bound: mean <= 0.5 of 255 and at most 1 % of the pixels off by more than 16, no max
    // (the demo golden's kind of bound, tests/stage/test_demo_golden.cpp). Each level's error is
    // at most half a pixel (entered at 0.375), but a rock is 1-3 pixels across, so a third of a
    // pixel at its outline flips single pixels completely (measured: max 227, mean 0.36, 0.49 %
    // over 16 with Mesa 22.3). A wrong level (a planet drawn as a blob, rocks missing, wrong
    // normals) changes far more.
    const orrery::testing::ImageDiff diff = orrery::testing::compare_images(full, coarse);
    MESSAGE("LOD on vs off: max ", diff.max, ", mean ", diff.mean, ", over 16: ", diff.over_16);
    CHECK(diff.mean <= 0.5);
    CHECK(diff.over_16 <= 0.01);
    // The same frame again: the levels stay (hysteresis), the picture too.
    CHECK(gl.render_image(frame, on) == coarse);
    // With the default sphere impostors every rock is a point: each is drawn as the sphere of
    // its volume, not its 6 x 4 polyhedron (whose outline is up to 13 % wider), shaded with the
    // texture's mean colour and one shadow tap, so single outline pixels differ more. Bound:
    // mean <= 0.75, <= 1 % over 16 (measured: max 220, mean 0.54, 0.80 % over 16, Mesa 22.3).
    ViewOptions impostors = on;
    impostors.impostor_pixels = ViewOptions{}.impostor_pixels;
    const Image points = gl.render_image(frame, impostors);
    CHECK(gl.renderer.stats().impostors >= 300); // of 400 rocks (measured: 383)
    const orrery::testing::ImageDiff point_diff = orrery::testing::compare_images(full, points);
    MESSAGE("impostors vs off: max ", point_diff.max, ", mean ", point_diff.mean,
            ", over 16: ", point_diff.over_16);
    CHECK(point_diff.mean <= 0.75);
    CHECK(point_diff.over_16 <= 0.01);
    // Views that draw full meshes whatever the switch says.
    ViewOptions course = on;
    course.look = Look::Course;
    (void)gl.render_image(frame, course);
    CHECK(gl.renderer.stats().lod_objects == 0);
    ViewOptions wire = on;
    wire.wireframe = true;
    (void)gl.render_image(frame, wire);
    CHECK(gl.renderer.stats().lod_objects == 0);
}

TEST_CASE("level of detail: a near object keeps its full mesh, the precondition on the error") {
    GlFixture gl(128);
    const MeshId planet = gl.renderer.add_mesh(geometry::sphere(1.0f, 48, 24), "planet");
    FrameInput frame;
    // Radius 1 at 2.2: about 92 pixels a unit at its near side, its first level's error (0.012)
    // over a pixel.
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 2.2f), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 10.0f);
    frame.point_lights.push_back({{2, 2, 2}});
    frame.draws.push_back({planet, glm::mat4(1.0f), {}});
    ViewOptions on;
    on.lod = true;
    const Image near = gl.render_image(frame, on);
    CHECK(gl.renderer.stats().lod_objects == 0);
    CHECK(near == gl.render_image(frame, {}));
    // Without chains (RendererOptions::lod_levels = 0) nothing changes either.
    GlFixture plain(64, RendererOptions{.lod_levels = 0});
    (void)plain.renderer.add_mesh(geometry::sphere(1.0f, 48, 24), "planet");
    frame.draws[0].world = glm::scale(glm::translate(glm::mat4(1.0f), {0, 0, -6}), glm::vec3(0.1f));
    (void)plain.render_image(frame, on);
    CHECK(plain.renderer.stats().lod_objects == 0);
    on.lod_error_pixels = 0.0f;
    CHECK_THROWS_AS((void)gl.renderer.render(frame, on, gl.hdr), PreconditionError);
}
