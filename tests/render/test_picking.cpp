// Object ids for picking: with an R32Ui second attachment the mesh pass writes each fragment's
// draw index + 1, 0 where no mesh is; the colour stays exactly what a colour-only target gets;
// the selection tint changes the selected object only; PixelProbe hands the same sample over
// without waiting.

#include "gl_fixture.hpp"
#include <orrery/testing/image_compare.hpp>

#include <chrono>
#include <thread>

#include <orrery/geometry/primitives.hpp>
#include <orrery/render/pixel_probe.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::render::testing;

namespace {

constexpr int size = 64;

RenderTarget target_with_ids() {
    auto target = RenderTarget::create({.width = size,
                                        .height = size,
                                        .colors = {ColorFormat::Rgba16F, ColorFormat::R32Ui},
                                        .depth = true,
                                        .linear_filter = false,
                                        .label = "hdr with ids"});
    REQUIRE_MESSAGE(target.ok(), target.error().describe());
    return std::move(target).value();
}

// Three unit spheres in a row at x = -1.5, 0, 1.5 (z = 0) seen from z = 6; the middle one is
// drawn first with another mesh, so the renderer's sort by mesh reorders them.
struct Row {
    FrameInput frame;
    glm::vec3 centres[3] = {{-1.5f, 0, 0}, {0, 0, 0}, {1.5f, 0, 0}};
};

Row row(MeshId sphere, MeshId other_sphere) {
    Row r;
    r.frame.camera.view = glm::lookAt(glm::vec3(0, 0, 6), glm::vec3(0), glm::vec3(0, 1, 0));
    r.frame.camera.projection = glm::perspective(glm::radians(50.0f), 1.0f, 1.0f, 20.0f);
    r.frame.point_lights.push_back({{0, 2, 6}, {}, {}});
    for (int i = 0; i < 3; ++i) {
        Material m;
        m.diffuse = glm::vec3(0.3f * float(i + 1), 0.5f, 0.2f);
        const glm::mat4 world =
            glm::scale(glm::translate(glm::mat4(1.0f), r.centres[i]), glm::vec3(0.6f));
        r.frame.draws.push_back({i == 1 ? other_sphere : sphere, world, m});
    }
    return r;
}

// The pixel a world point projects to (column from the left, row from the top).
glm::ivec2 project(const Camera& camera, glm::vec3 p) {
    const glm::vec4 clip = camera.projection * camera.view * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<int>((ndc.x * 0.5f + 0.5f) * size),
            static_cast<int>((0.5f - ndc.y * 0.5f) * size)};
}

} // namespace

TEST_CASE("the mesh pass writes draw index + 1 under each object and 0 on the background") {
    GlFixture gl(size);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 24, 16), "sphere");
    const MeshId other = gl.renderer.add_mesh(geometry::sphere(1.0f, 16, 12), "other");
    // Draws 0 and 2 use mesh 1, draw 1 uses mesh 0: the renderer's sort by mesh draws them in
    // the order 1, 0, 2, and the ids must still be the submission order's.
    const Row r = row(other, sphere);
    RenderTarget target = target_with_ids();
    REQUIRE(gl.renderer.render(r.frame, {}, target).ok());
    for (int i = 0; i < 3; ++i) {
        const glm::ivec2 p = project(r.frame.camera, r.centres[i]);
        const PixelSample sample = read_pixel_sample(target, 1, p.x, p.y);
        INFO("object " << i << " at " << p.x << ", " << p.y);
        CHECK(sample.object == static_cast<std::uint32_t>(i + 1));
        // The ray to the centre meets the sphere (radius 0.6) at |c| - 0.6 from the eye, at view
        // depth d = (|c| - 0.6) * 6 / |c|; window depth with near 1, far 20 is
        // (1/n - 1/d) / (1/n - 1/f). The tessellation and the pixel grid move d by < 0.3 %.
        const float c = glm::length(r.centres[i] - glm::vec3(0, 0, 6));
        const float d = (c - 0.6f) * 6.0f / c;
        const float expected = (1.0f - 1.0f / d) / (1.0f - 1.0f / 20.0f);
        CHECK(sample.depth == doctest::Approx(expected).epsilon(0.002));
    }
    const PixelSample corner = read_pixel_sample(target, 1, 0, 0);
    CHECK(corner.object == no_object);
    CHECK(corner.depth == 1.0f);
}

TEST_CASE("the id attachment leaves the colour exactly as a colour-only target has it") {
    GlFixture gl(size);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 24, 16), "sphere");
    Row r = row(sphere, sphere);
    ViewOptions with_lines;
    with_lines.axes = true;
    with_lines.normals = true;
    const std::vector<glm::vec4> plain = gl.render_hdr(r.frame, with_lines);
    RenderTarget target = target_with_ids();
    REQUIRE(gl.renderer.render(r.frame, with_lines, target).ok());
    CHECK(target.read_float(0) == plain);
    // The lines drawn after the meshes write no ids: the axes cross the background at the
    // centre row's far left, where the id stays 0.
    CHECK(read_pixel_sample(target, 1, 1, size / 2).object == no_object);
}

TEST_CASE("the highlight tints the selected object and nothing else") {
    GlFixture gl(size);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 24, 16), "sphere");
    const Row r = row(sphere, sphere);
    const std::vector<glm::vec4> plain = gl.render_hdr(r.frame);
    ViewOptions selected;
    selected.highlight = 2;
    const std::vector<glm::vec4> tinted = gl.render_hdr(r.frame, selected);
    const glm::ivec2 left = project(r.frame.camera, r.centres[0]);
    const glm::ivec2 right = project(r.frame.camera, r.centres[2]);
    CHECK(gl.hdr_at(tinted, left.x, left.y) == gl.hdr_at(plain, left.x, left.y));
    const glm::vec4 before = gl.hdr_at(plain, right.x, right.y);
    const glm::vec4 after = gl.hdr_at(tinted, right.x, right.y);
    const glm::vec3 expected =
        glm::mix(glm::vec3(before), selected.highlight_color, selected.highlight_strength);
    CHECK(after.r == doctest::Approx(expected.r).epsilon(0.01));
    CHECK(after.g == doctest::Approx(expected.g).epsilon(0.01));
    CHECK(after.b == doctest::Approx(expected.b).epsilon(0.01));
    CHECK(gl.hdr_at(tinted, 0, 0) == gl.hdr_at(plain, 0, 0));
}

TEST_CASE("PixelProbe returns the sample read_pixel_sample reads, once, without waiting") {
    GlFixture gl(size);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 24, 16), "sphere");
    const Row r = row(sphere, sphere);
    RenderTarget target = target_with_ids();
    REQUIRE(gl.renderer.render(r.frame, {}, target).ok());
    const glm::ivec2 p = project(r.frame.camera, r.centres[2]);
    PixelProbe probe = PixelProbe::create();
    CHECK_FALSE(probe.pending());
    CHECK_FALSE(probe.poll().has_value());
    probe.request(target, 1, p.x, p.y);
    CHECK(probe.pending());
    std::optional<PixelSample> sample;
    for (int i = 0; i < 500 && !sample; ++i) {
        sample = probe.poll();
        if (!sample) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }
    REQUIRE(sample.has_value());
    const PixelSample direct = read_pixel_sample(target, 1, p.x, p.y);
    CHECK(sample->object == 3);
    CHECK(sample->object == direct.object);
    CHECK(sample->depth == direct.depth);
    CHECK_FALSE(probe.pending());
    CHECK_FALSE(probe.poll().has_value());
}

TEST_CASE("reading a sample outside the target or from a colour attachment is refused") {
    GlFixture gl(size);
    RenderTarget target = target_with_ids();
    CHECK_THROWS_AS((void)read_pixel_sample(target, 1, size, 0), PreconditionError);
    CHECK_THROWS_AS((void)read_pixel_sample(target, 0, 0, 0), PreconditionError);
}
