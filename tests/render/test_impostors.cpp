// Sphere impostors (ViewOptions::impostor_pixels): a draw a few pixels wide is one point shaded
// as its mesh's volume sphere. Checked against the formulas under an orthographic camera (4
// pixels a unit, so the sprite's geometry is exact): the pixels drawn are those whose centre lies
// inside the sphere's outline, each lit as the sphere's surface there; the choice by size with
// its hysteresis; no impostor for a flat mesh, with explode, with LOD off or without levels; and
// an impostor's shadow falls where the mesh's does.

#include "gl_fixture.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <orrery/geometry/primitives.hpp>
#include <orrery/render/lod.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::render::testing;

namespace {

constexpr int size = 64;
constexpr float pixels_per_unit = 4.0f; // the orthographic camera below: 16 units over 64 px

FrameInput ortho_frame() {
    FrameInput frame;
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::ortho(-8.0f, 8.0f, -8.0f, 8.0f, 0.1f, 20.0f);
    frame.ambient_light = glm::vec3(0.0f);
    return frame;
}

ViewOptions impostors_at(float pixels) {
    ViewOptions view;
    view.lod = true;
    view.impostor_pixels = pixels;
    return view;
}

} // namespace

TEST_CASE("impostors: the pixels inside the sphere's outline, each lit as the sphere there") {
    GlFixture gl(size);
    const geometry::MeshData ball = geometry::sphere(1.0f, 48, 24);
    const MeshId mesh = gl.renderer.add_mesh(ball, "ball");
    const auto sphere = volume_sphere(ball);
    REQUIRE(sphere.has_value());
    FrameInput frame = ortho_frame();
    // A light from the camera: n . l is the sphere's normal's z, sqrt(1 - c^2) at outline
    // coordinate c. Diffuse only.
    frame.directional_lights.push_back({{0, 0, 1}});
    Material m;
    m.diffuse = {0.5f, 0.25f, 0.125f};
    m.ambient = glm::vec3(0.0f);
    const float scale = 4.0f; // radius 4 * r_v: 16 pixels
    frame.draws.push_back({mesh, glm::scale(glm::mat4(1.0f), glm::vec3(scale)), m});

    // Forced (the sphere is 32 pixels across, far above any useful threshold).
    const std::vector<glm::vec4> pixels = gl.render_hdr(frame, impostors_at(1000.0f));
    const RenderStats stats = gl.renderer.stats();
    CHECK(stats.impostors == 1);
    CHECK(stats.lod_objects == 1);
    CHECK(stats.triangles == 0);
    CHECK(stats.lod_triangles_saved == ball.triangle_count());

    const float radius_px = scale * sphere->radius * pixels_per_unit;
    int inside = 0;
    int drawn = 0;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            // Pixel centres against the outline centred at (32, 32), y up in the image's rows.
            const glm::vec2 c((static_cast<float>(x) + 0.5f - 32.0f) / radius_px,
                              (32.0f - static_cast<float>(y) - 0.5f) / radius_px);
            const float rr = glm::dot(c, c);
            const glm::vec4 got = gl.hdr_at(pixels, x, y);
            const bool lit = got.r > 0.0f;
            drawn += lit ? 1 : 0;
            if (rr < 0.99f) {
                ++inside;
                CHECK_MESSAGE(lit, "pixel ", x, ",", y, " inside the outline is not drawn");
                if ((x + y) % 7 == 0) {
                    check_rgb(got, m.diffuse * std::sqrt(1.0f - rr),
                              "pixel " + std::to_string(x) + "," + std::to_string(y));
                }
            } else if (rr > 1.01f) {
                CHECK_MESSAGE(!lit, "pixel ", x, ",", y, " outside the outline is drawn");
            }
        }
    }
    // The outline's area (pi r^2 = 804 pixels), give or take the pixels on its edge.
    CHECK(inside > 760);
    CHECK(std::abs(drawn - inside) < 30);

    // Lit from above and from the right, the impostor's top and right pixels are the lit ones
    // (the point's coordinates run down the image: the shading must not be mirrored), as the
    // mesh's.
    for (const glm::vec3 towards : {glm::vec3(0, 1, 0.2f), glm::vec3(1, 0, 0.2f)}) {
        CAPTURE(towards.x);
        frame.directional_lights = {{towards}};
        for (const float limit : {1000.0f, 0.0f}) {
            const std::vector<glm::vec4> side = gl.render_hdr(frame, impostors_at(limit));
            const bool up = towards.y > 0.0f;
            // 12 pixels from the centre towards the light, and away from it.
            const glm::vec4 near = up ? gl.hdr_at(side, 32, 20) : gl.hdr_at(side, 44, 32);
            const glm::vec4 far = up ? gl.hdr_at(side, 32, 43) : gl.hdr_at(side, 19, 32);
            CHECK(near.r > 0.2f);
            CHECK(far.r < 0.05f);
        }
    }
    frame.directional_lights = {{{0, 0, 1}}};

    // The mesh at the same size covers about the same pixels: its outline, a polygon through
    // points of the unit sphere, is a little larger than its volume sphere's (r_v = 0.997):
    // 18 pixels of 800 here, within 3 %.
    const std::vector<glm::vec4> full = gl.render_hdr(frame, impostors_at(0.0f));
    CHECK(gl.renderer.stats().impostors == 0);
    int mesh_drawn = 0;
    for (const glm::vec4& p : full) {
        mesh_drawn += p.r > 0.0f ? 1 : 0;
    }
    CHECK(std::abs(mesh_drawn - drawn) < drawn * 3 / 100);
}

TEST_CASE("impostors: chosen below the size with hysteresis, never flat, exploded or without LOD") {
    GlFixture gl(size);
    const MeshId ball = gl.renderer.add_mesh(geometry::sphere(1.0f, 48, 24), "ball");
    const MeshId flat = gl.renderer.add_mesh(xz_plane(4), "plane");
    FrameInput frame = ortho_frame();
    frame.directional_lights.push_back({{0, 0, 1}});
    // The bounding sphere (radius 1) `diameter` pixels across.
    const auto at = [&](float diameter) {
        const float s = diameter / (2.0f * pixels_per_unit);
        frame.draws = {{ball, glm::scale(glm::mat4(1.0f), glm::vec3(s)), {}}};
        (void)gl.render_hdr(frame, impostors_at(4.0f));
        return gl.renderer.stats().impostors;
    };
    CHECK(at(3.5f) == 0); // entered below 4 * (1 - lod_hysteresis) = 3 pixels
    CHECK(at(2.9f) == 1);
    CHECK(at(3.5f) == 1); // kept below 4
    CHECK(at(4.1f) == 0);
    CHECK(at(1.0f) == 1);

    // A plane has no volume: it keeps its triangles however small.
    frame.draws = {{flat, glm::scale(glm::mat4(1.0f), glm::vec3(0.1f)), {}}};
    (void)gl.render_hdr(frame, impostors_at(4.0f));
    CHECK(gl.renderer.stats().impostors == 0);

    frame.draws = {{ball, glm::scale(glm::mat4(1.0f), glm::vec3(0.1f)), {}}};
    ViewOptions exploded = impostors_at(4.0f);
    exploded.explode = 0.01f;
    (void)gl.render_hdr(frame, exploded);
    CHECK(gl.renderer.stats().impostors == 0);
    ViewOptions off = impostors_at(4.0f);
    off.lod = false;
    (void)gl.render_hdr(frame, off);
    CHECK(gl.renderer.stats().impostors == 0);
    GlFixture plain(size, RendererOptions{.lod_levels = 0});
    const MeshId plain_ball = plain.renderer.add_mesh(geometry::sphere(1.0f, 48, 24), "ball");
    frame.draws = {{plain_ball, glm::scale(glm::mat4(1.0f), glm::vec3(0.1f)), {}}};
    (void)plain.render_hdr(frame, impostors_at(4.0f));
    CHECK(plain.renderer.stats().impostors == 0);
}

TEST_CASE("impostors: an impostor's shadow falls where its mesh's does") {
    GlFixture gl(size);
    const MeshId ball = gl.renderer.add_mesh(geometry::sphere(1.0f, 48, 24), "ball");
    const MeshId ground = gl.renderer.add_mesh(xz_plane(8), "ground");
    FrameInput frame;
    // Looking straight down at the ground (y = 0, 16 units wide), a ball of radius 1 at y = 2,
    // the light 45 degrees off to +x: the shadow's centre is 2 units towards -x, 8 pixels left.
    frame.camera.view = glm::lookAt(glm::vec3(0, 10, 0), glm::vec3(0), glm::vec3(0, 0, -1));
    frame.camera.projection = glm::ortho(-8.0f, 8.0f, -8.0f, 8.0f, 0.1f, 20.0f);
    frame.ambient_light = glm::vec3(0.1f);
    frame.directional_lights.push_back({{1, 1, 0}, {}, true});
    Material m;
    m.ambient = glm::vec3(1.0f);
    frame.draws.push_back({ground, glm::scale(glm::mat4(1.0f), glm::vec3(8.0f)), m});
    frame.draws.push_back({ball, glm::translate(glm::mat4(1.0f), {0, 2, 0}), m});
    const float unlit = 0.1f * m.ambient.r; // the global ambient alone
    const float lit = unlit + m.diffuse.r * std::sqrt(0.5f);
    for (const float pixels : {0.0f, 1000.0f}) {
        CAPTURE(pixels);
        const std::vector<glm::vec4> image = gl.render_hdr(frame, impostors_at(pixels));
        CHECK(gl.renderer.stats().impostors == (pixels > 0.0f ? 1u : 0u));
        // Row 32 (z = 0): the shadow's centre at x = -2 (pixel 24), lit ground at x = -6.
        CHECK(gl.hdr_at(image, 24, 32).r == doctest::Approx(unlit).epsilon(0.02));
        CHECK(gl.hdr_at(image, 8, 32).r == doctest::Approx(lit).epsilon(0.02));
    }
}
