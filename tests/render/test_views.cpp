// The debug views and the drawing strategies: explode 0 and wireframe off are neutral,
// instancing does not change a pixel, wireframe/axes/paths/normals draw what they promise.

#include "gl_fixture.hpp"
#include <orrery/testing/image_compare.hpp>

#include <orrery/geometry/primitives.hpp>
#include <orrery/render/culling.hpp>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/constants.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::render::testing;
using namespace orrery::testing;

namespace {

Camera perspective_camera(glm::vec3 eye, float aspect = 1.0f) {
    Camera camera;
    camera.view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    camera.projection = glm::perspective(glm::radians(60.0f), aspect, 0.5f, 100.0f);
    return camera;
}

// A lit frame with two meshes, several objects each (interleaved in submission order), every
// light kind, specular and emissive: something every mode changes.
FrameInput busy_frame(MeshId sphere, MeshId box) {
    FrameInput frame;
    frame.camera = perspective_camera({3.0f, 4.0f, 5.0f});
    frame.ambient_light = glm::vec3(1.0f);
    frame.point_lights.push_back({{2, 3, 1}, {}, {1.0f, 0.05f, 0.01f}});
    frame.directional_lights.push_back({{-1, 1, 0.5f}, {{0, 0, 0}, {0.3f, 0.3f, 0.5f}, {0, 0, 0}}});
    SpotLight spot;
    spot.position = {0, 4, 0};
    spot.direction = {0, -1, 0};
    spot.inner_cutoff = 15.0f;
    spot.outer_cutoff = 25.0f;
    frame.spot_lights.push_back(spot);
    for (int i = 0; i < 9; ++i) {
        Material m;
        m.diffuse = {0.2f + 0.08f * float(i), 0.5f, 0.9f - 0.08f * float(i)};
        m.ambient = m.diffuse * 0.1f;
        m.specular = glm::vec3(0.6f);
        m.shininess = 32.0f;
        m.emissive = i == 4 ? glm::vec3(0.3f, 0.1f, 0.0f) : glm::vec3(0.0f);
        const glm::vec3 at{float(i % 3) * 1.4f - 1.4f, 0.0f, float(i / 3) * 1.4f - 1.4f};
        const glm::mat4 world = glm::scale(glm::translate(glm::mat4(1.0f), at), glm::vec3(0.5f));
        frame.draws.push_back({i % 2 == 0 ? sphere : box, world, m});
    }
    return frame;
}

int count_pixels(const Image& image, auto&& predicate) {
    int n = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            n += predicate(image.at(x, y)) ? 1 : 0;
        }
    }
    return n;
}

} // namespace

TEST_CASE("instanced and one-draw-per-object rendering give identical pixels") {
    GlFixture gl(96);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 16, 12), "sphere");
    const MeshId box = gl.renderer.add_mesh(geometry::box(2.0f, 2), "box");
    const FrameInput frame = busy_frame(sphere, box);
    ViewOptions view;
    view.instancing = true;
    const Image instanced = gl.render_image(frame, view);
    CHECK(gl.renderer.stats().mesh_draw_calls == 2); // one per mesh
    CHECK(gl.renderer.stats().objects == 9);
    view.instancing = false;
    const Image separate = gl.render_image(frame, view);
    CHECK(gl.renderer.stats().mesh_draw_calls == 9);
    CHECK(instanced == separate);
    // The frame is not trivially empty.
    CHECK(count_pixels(instanced, [](Image::Pixel p) { return p.r + p.g + p.b > 30; }) > 1000);
}

TEST_CASE("10 000 objects sharing a mesh are one draw call") {
    GlFixture gl(32);
    const MeshId box = gl.renderer.add_mesh(geometry::box(1.0f, 1), "box");
    FrameInput frame;
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 150), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 1000.0f);
    for (int i = 0; i < 10000; ++i) {
        const glm::vec3 at{float(i % 100) - 50.0f, float(i / 100) - 50.0f, 0.0f};
        frame.draws.push_back({box, glm::translate(glm::mat4(1.0f), at), {}});
    }
    const auto pixels = gl.render_hdr(frame);
    CHECK(gl.renderer.stats().mesh_draw_calls == 1);
    CHECK(gl.renderer.stats().triangles == 10000u * 12u);
    // The grid of touching boxes fills the middle of the view with the ambient colour 0.2 * 1;
    // outside the grid (x > 49.5 at the right) stays black: instances got their own transforms.
    CHECK(gl.hdr_at(pixels, 16, 16).r == doctest::Approx(0.2f).epsilon(1e-3));
    CHECK(gl.hdr_at(pixels, 31, 16).r == 0.0f);
}

TEST_CASE("explode 0 through the geometry stage leaves the picture unchanged, explode K moves it") {
    GlFixture gl(96);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 16, 12), "sphere");
    const MeshId box = gl.renderer.add_mesh(geometry::box(2.0f, 2), "box");
    const FrameInput frame = busy_frame(sphere, box);
    ViewOptions plain;
    const Image reference = gl.render_image(frame, plain);
    ViewOptions through_geometry;
    through_geometry.force_geometry_stage = true;
    through_geometry.explode = 0.0f;
    CHECK(gl.render_image(frame, through_geometry) == reference);
    ViewOptions exploded;
    exploded.explode = 0.3f;
    const ImageDiff diff = compare_images(gl.render_image(frame, exploded), reference);
    CHECK(diff.over_16 > 0.02); // triangles visibly moved
}

TEST_CASE("wireframe off is the default lit picture, wireframe on is white unlit edges") {
    GlFixture gl(96);
    const MeshId box = gl.renderer.add_mesh(geometry::box(2.0f, 1), "box");
    FrameInput frame;
    frame.camera = perspective_camera({2.5f, 2.0f, 3.0f});
    Material red;
    red.diffuse = {0.8f, 0.1f, 0.1f};
    frame.draws.push_back({box, glm::mat4(1.0f), red});
    frame.directional_lights.push_back({{1, 1, 1}, {}});
    ViewOptions off;
    off.wireframe = false;
    const Image lit = gl.render_image(frame, off);
    CHECK(lit == gl.render_image(frame, ViewOptions{}));
    ViewOptions on;
    on.wireframe = true;
    const Image wire = gl.render_image(frame, on);
    // Only pure white and black pixels: unlit and not antialiased.
    CHECK(count_pixels(wire, [](Image::Pixel p) {
              return !(p == Image::Pixel{255, 255, 255, 255} || p == Image::Pixel{0, 0, 0, 255});
          }) == 0);
    const int white = count_pixels(wire, [](Image::Pixel p) { return p.r == 255; });
    const int filled = count_pixels(lit, [](Image::Pixel p) { return p.r > 0; });
    CHECK(white > 100);
    CHECK(white < filled / 3); // edges only, not the faces
    // The centre of the front face is inside a face: no edge there in wireframe, lit when filled.
    CHECK(wire.at(48, 52) == Image::Pixel{0, 0, 0, 255});
}

TEST_CASE("wireframe culls back faces: a box seen along an axis shows one square") {
    GlFixture gl(64);
    const MeshId box = gl.renderer.add_mesh(geometry::box(1.0f, 1), "box");
    FrameInput frame;
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(30.0f), 1.0f, 1.0f, 10.0f);
    frame.draws.push_back({box, glm::mat4(1.0f), {}});
    ViewOptions view;
    view.wireframe = true;
    const Image wire = gl.render_image(frame, view);
    // Front face z = 0.5 at distance 4.5 spans tan-projected half-size (0.5/4.5)/tan(15deg) =
    // 0.4147 of the half-viewport: x in [32 - 13.3, 32 + 13.3]. The back face (z = -0.5) would
    // draw a smaller square at half-size 0.5/5.5/tan(15) * 32 = 10.9 px: column 32 +- 11 stays
    // dark because back faces are culled.
    CHECK(wire.at(32, 32 - 11) == Image::Pixel{0, 0, 0, 255});
    CHECK(wire.at(32 + 11, 32) == Image::Pixel{0, 0, 0, 255});
    const int white_row =
        count_pixels(crop(wire, 0, 32 - 15, 64, 4), [](Image::Pixel p) { return p.r == 255; });
    CHECK(white_row > 30); // the front square's top edge
}

TEST_CASE("a mirroring world matrix draws the outside: a box scaled by -1 is the same box") {
    // scale(-1, 1, 1) maps the box onto itself but turns its triangles clockwise: drawn with
    // counter-clockwise front faces its inside would show (dark, lit from behind). With a
    // shadowed point light above a ground plane the shadow must be the same too.
    GlFixture gl(96);
    const MeshId box = gl.renderer.add_mesh(geometry::box(1.0f, 2), "box");
    const MeshId ground = gl.renderer.add_mesh(geometry::plane(6.0f, 2), "ground");
    FrameInput frame;
    frame.camera.view =
        glm::lookAt(glm::vec3(2.5f, 2.0f, 3.5f), glm::vec3(0.0f, -0.3f, 0.0f), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(45.0f), 1.0f, 0.5f, 20.0f);
    Material orange;
    orange.diffuse = glm::vec3(0.8f, 0.45f, 0.2f);
    frame.draws.push_back({box, glm::mat4(1.0f), orange});
    frame.draws.push_back(
        {ground, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.5f, 0.0f)), {}});
    frame.point_lights.push_back({{1.2f, 2.5f, 0.8f}, {}, {}, true});
    const auto plain = gl.render_hdr(frame);
    for (const glm::vec3 mirror :
         {glm::vec3(-1, 1, 1), glm::vec3(1, 1, -1), glm::vec3(-1, -1, -1)}) {
        CAPTURE(mirror);
        frame.draws[0].world = glm::scale(glm::mat4(1.0f), mirror);
        const auto mirrored = gl.render_hdr(frame);
        REQUIRE(mirrored.size() == plain.size());
        float worst = 0.0f;
        for (std::size_t i = 0; i < plain.size(); ++i) {
            worst = std::max(worst, glm::length(glm::vec3(mirrored[i] - plain[i])));
        }
        // The faces' quads split along the other diagonal: the same colours to float rounding
        // of the interpolation (the inside would differ by the whole lit colour, about 0.5).
        CHECK(worst < 2e-3f);
    }
}

TEST_CASE("axes are red X, green Y, blue Z, unlit, through the origin") {
    GlFixture gl(64);
    FrameInput frame;
    // Looking down -Z from +Z: X runs right along the middle row, Y up the middle column; Z is
    // end-on (a point at the centre). Lines one pixel off centre in a 64 px image fall on row or
    // column 31 or 32.
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 100.0f);
    ViewOptions view;
    view.axes = true;
    const Image image = gl.render_image(frame, view);
    const auto is = [](Image::Pixel p, int r, int g, int b) {
        return p.r == r && p.g == g && p.b == b;
    };
    const auto on_row = [&](int x, int r, int g, int b) {
        return is(image.at(x, 31), r, g, b) || is(image.at(x, 32), r, g, b);
    };
    const auto on_column = [&](int y, int r, int g, int b) {
        return is(image.at(31, y), r, g, b) || is(image.at(32, y), r, g, b);
    };
    CHECK(on_row(5, 255, 0, 0));
    CHECK(on_row(58, 255, 0, 0));
    CHECK(on_column(5, 0, 255, 0));
    CHECK(on_column(58, 0, 255, 0));
    CHECK(is(image.at(10, 10), 0, 0, 0));
    // Tilted so Z shows: from +X looking at the origin, Z runs horizontally.
    frame.camera.view = glm::lookAt(glm::vec3(5, 0, 0), glm::vec3(0), glm::vec3(0, 1, 0));
    const Image side = gl.render_image(frame, view);
    CHECK((is(side.at(5, 31), 0, 0, 255) || is(side.at(5, 32), 0, 0, 255)));
}

TEST_CASE("paths are drawn as closed loops only when asked") {
    GlFixture gl(64);
    FrameInput frame;
    frame.camera = top_down_camera();
    Path square;
    square.points = {{-0.5f, 0, -0.5f}, {0.5f, 0, -0.5f}, {0.5f, 0, 0.5f}, {-0.5f, 0, 0.5f}};
    square.color = {1.0f, 1.0f, 1.0f};
    frame.paths.push_back(square);
    const Image hidden = gl.render_image(frame, {});
    CHECK(count_pixels(hidden, [](Image::Pixel p) { return p.r > 0; }) == 0);
    ViewOptions view;
    view.paths = true;
    const Image shown = gl.render_image(frame, view);
    // x = -0.5 is pixel column 16; the closing segment (last point back to the first) is that
    // left edge, so it proves the loop is closed.
    const int left_edge =
        count_pixels(crop(shown, 15, 20, 2, 24), [](Image::Pixel p) { return p.r == 255; });
    CHECK(left_edge >= 20);
    CHECK(count_pixels(shown, [](Image::Pixel p) { return p.r == 255; }) > 4 * 28);
}

TEST_CASE("the normals view draws a line of the requested length along each vertex normal") {
    GlFixture gl(64);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(1), "plane");
    FrameInput frame;
    // Looking along -Z at the plane edge-on: normals (+Y) are vertical lines from y = 0.
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f, 20.0f);
    frame.draws.push_back({plane, glm::mat4(1.0f), {}});
    ViewOptions view;
    view.normals = true;
    view.normal_length = 1.0f; // 16 px at 4 world units per 64 px
    view.normal_color = {0.0f, 1.0f, 0.0f};
    const Image image = gl.render_image(frame, view);
    // Vertices at x = +-1 -> columns 16 and 48; the lines span rows 16..32 (y from 1 to 0).
    const auto green = [](Image::Pixel p) { return p.g == 255 && p.r == 0; };
    const int left = count_pixels(crop(image, 15, 16, 3, 16), green);
    const int right = count_pixels(crop(image, 47, 16, 3, 16), green);
    CHECK(left >= 14);
    CHECK(right >= 14);
    CHECK(count_pixels(crop(image, 15, 0, 3, 14), green) == 0); // no longer than asked
}

TEST_CASE("render() refuses unknown meshes, unknown texture layers and too many lights") {
    GlFixture gl(16);
    FrameInput frame;
    frame.draws.push_back({3, glm::mat4(1.0f), {}});
    auto status = gl.renderer.render(frame, {}, gl.hdr);
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().message.find("mesh 3") != std::string::npos);
    frame.draws[0].mesh = gl.renderer.add_mesh(xz_plane(), "plane");
    frame.draws[0].material.texture_layer = 0;
    status = gl.renderer.render(frame, {}, gl.hdr);
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().message.find("texture layer 0") != std::string::npos);
    frame.draws[0].material.texture_layer = -1;
    frame.point_lights.resize(max_lights_per_kind + 1);
    status = gl.renderer.render(frame, {}, gl.hdr);
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().message.find("exceed the limit of 16") != std::string::npos);
    frame.point_lights.resize(max_lights_per_kind); // the limit itself is fine
    CHECK(gl.renderer.render(frame, {}, gl.hdr).ok());
}

TEST_CASE("every light slot up to the limit contributes") {
    GlFixture gl(16);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    FrameInput frame;
    frame.camera = top_down_camera();
    Material m;
    m.diffuse = glm::vec3(1.0f);
    m.ambient = glm::vec3(0.0f);
    frame.draws.push_back({plane, glm::mat4(1.0f), m});
    // 16 directional lights straight up, each 1/64 bright: the sum is exactly 16/64 = 0.25.
    for (int i = 0; i < max_lights_per_kind; ++i) {
        frame.directional_lights.push_back({{0, 1, 0}, {{0, 0, 0}, glm::vec3(1.0f / 64.0f), {}}});
    }
    const auto pixels = gl.render_hdr(frame);
    CHECK(gl.hdr_at(pixels, 8, 8).r == doctest::Approx(0.25f).epsilon(1e-3));
}

TEST_CASE("bounding spheres hold every vertex and follow the world matrix") {
    const geometry::MeshData box = geometry::box(2.0f, 1);
    const BoundingSphere sphere = bounding_sphere(box);
    CHECK(glm::length(sphere.center) == doctest::Approx(0.0f));
    CHECK(sphere.radius == doctest::Approx(std::sqrt(3.0f)).epsilon(1e-5));
    const glm::mat4 world = glm::scale(glm::translate(glm::mat4(1.0f), {5, 0, 0}), {1, 3, 2});
    const BoundingSphere moved = transform_sphere(sphere, world);
    CHECK(moved.center.x == doctest::Approx(5.0f));
    CHECK(moved.radius == doctest::Approx(3.0f * std::sqrt(3.0f)).epsilon(1e-5)); // longest axis
    // A unit sphere at the origin, seen from z = 5 looking at -Z with a 60 degree cone.
    const Camera camera = perspective_camera({0.0f, 0.0f, 5.0f});
    const Frustum frustum(camera.projection * camera.view);
    CHECK_FALSE(frustum.outside({{0, 0, 0}, 1.0f}));
    CHECK(frustum.outside({{0, 0, 10}, 1.0f}));        // behind the eye
    CHECK(frustum.outside({{0, 0, -200}, 1.0f}));      // beyond far = 100
    CHECK(frustum.outside({{20, 0, 0}, 1.0f}));        // far to the right
    CHECK_FALSE(frustum.outside({{20, 0, 0}, 18.0f})); // its edge reaches into the view
}

TEST_CASE("projected_rect holds every point of the sphere, and the whole view behind the eye") {
    const Camera camera = perspective_camera({0.0f, 0.0f, 5.0f});
    const glm::mat4 clip_from_world = camera.projection * camera.view;
    const auto ndc = [&](glm::vec3 p) {
        const glm::vec4 q = clip_from_world * glm::vec4(p, 1.0f);
        return glm::vec2(q) / q.w;
    };
    for (const BoundingSphere sphere :
         {BoundingSphere{{0.0f, 0.0f, 0.0f}, 1.0f}, BoundingSphere{{1.5f, -0.7f, -3.0f}, 0.4f},
          BoundingSphere{{-0.3f, 0.9f, 3.5f}, 0.2f}}) {
        CAPTURE(sphere.center);
        const NdcRect rect = projected_rect(sphere, clip_from_world);
        REQUIRE_FALSE(rect.empty());
        // Points all over the sphere (a latitude-longitude grid) project inside the rectangle,
        // and the rectangle is not much bigger than their box (the cube's corners reach at most
        // sqrt(3) radii out, nearer the eye).
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (int i = 0; i <= 32; ++i) {
            for (int j = 0; j < 64; ++j) {
                const float theta = glm::pi<float>() * static_cast<float>(i) / 32.0f;
                const float phi = glm::two_pi<float>() * static_cast<float>(j) / 64.0f;
                const glm::vec3 on =
                    sphere.center + sphere.radius * glm::vec3(std::sin(theta) * std::cos(phi),
                                                              std::cos(theta),
                                                              std::sin(theta) * std::sin(phi));
                const glm::vec2 p = glm::clamp(ndc(on), glm::vec2(-1.0f), glm::vec2(1.0f));
                CHECK(p.x >= rect.lo.x);
                CHECK(p.y >= rect.lo.y);
                CHECK(p.x <= rect.hi.x);
                CHECK(p.y <= rect.hi.y);
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        }
        CHECK((rect.hi.x - rect.lo.x) * (rect.hi.y - rect.lo.y) <
              4.0f * (hi.x - lo.x) * (hi.y - lo.y));
    }
    // A sphere around the eye, or one reaching behind it, has no bound: the whole view.
    for (const BoundingSphere sphere :
         {BoundingSphere{{0.0f, 0.0f, 5.0f}, 0.1f}, BoundingSphere{{0.0f, 0.0f, 4.0f}, 1.5f}}) {
        const NdcRect rect = projected_rect(sphere, clip_from_world);
        CHECK(rect.lo == glm::vec2(-1.0f));
        CHECK(rect.hi == glm::vec2(1.0f));
    }
    // Orthographic: exactly the sphere's box, clamped to the view.
    const glm::mat4 ortho = glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 0.0f, 10.0f);
    const NdcRect square = projected_rect({{1.0f, 0.0f, -5.0f}, 0.5f}, ortho);
    CHECK(square.lo.x == doctest::Approx(0.25f));
    CHECK(square.hi.x == doctest::Approx(0.75f));
    CHECK(square.lo.y == doctest::Approx(-0.25f));
    const NdcRect edge = projected_rect({{2.0f, 0.0f, -5.0f}, 0.5f}, ortho);
    CHECK(edge.hi.x == 1.0f);
    CHECK(projected_rect({{4.0f, 0.0f, -5.0f}, 0.5f}, ortho).empty()); // wholly to the right
    NdcRect both = square;
    both.unite(NdcRect{});
    CHECK(both.lo == square.lo);
    both.unite(edge);
    CHECK(both.hi.x == 1.0f);
    CHECK(both.lo.x == doctest::Approx(0.25f));
}

TEST_CASE("frustum culling leaves out objects outside the view and changes no pixel") {
    GlFixture gl(96);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 16, 12), "sphere");
    const MeshId box = gl.renderer.add_mesh(geometry::box(2.0f, 2), "box");
    FrameInput frame = busy_frame(sphere, box);
    // The camera is at (3, 4, 5) looking at the origin: these four are behind it, beyond the
    // far plane (100), far to one side and far below. Clipping hides them anyway, so the
    // picture must be the same whether they are culled or not.
    const glm::vec3 outside[] = {{9, 12, 15}, {-80, -100, -120}, {60, 0, -60}, {0, -90, 0}};
    for (const glm::vec3& at : outside) {
        frame.draws.push_back({box, glm::translate(glm::mat4(1.0f), at), {}});
    }
    // A large sphere centred outside the view whose edge reaches into it: kept.
    frame.draws.push_back(
        {sphere, glm::scale(glm::translate(glm::mat4(1.0f), {-7, 0, 0}), glm::vec3(6.0f)), {}});
    ViewOptions view;
    view.instancing = false; // one draw per object, so draw calls count the objects drawn
    view.culling = true;
    const Image culled = gl.render_image(frame, view);
    const RenderStats on = gl.renderer.stats();
    CHECK(on.objects == 14);
    CHECK(on.objects_culled == 4);
    CHECK(on.mesh_draw_calls == 10);
    CHECK(on.triangles_culled == 4u * 2u * 6u * 4u); // box(2, 2): 6 faces of 2x2 quads
    view.culling = false;
    const Image all = gl.render_image(frame, view);
    const RenderStats off = gl.renderer.stats();
    CHECK(off.objects_culled == 0);
    CHECK(off.triangles_culled == 0);
    CHECK(off.mesh_draw_calls == 14);
    CHECK(off.triangles == on.triangles + on.triangles_culled);
    CHECK(culled == all);
    // Instanced, culling changes nothing either (runs are made of the drawn objects only).
    view.instancing = true;
    view.culling = true;
    CHECK(gl.render_image(frame, view) == all);
    CHECK(gl.renderer.stats().objects_culled == 4);
}

TEST_CASE("textures of different sizes keep their sizes and all sample correctly") {
    // Two flat textures of different sizes in one frame (two arrays), each on a full-screen quad
    // half: the colours come out exactly, whatever the array each lives in.
    GlFixture gl(32, RendererOptions{16});
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    Image red(64, 8); // scaled down to 16x2 (16 a side at most)
    Image blue(3, 5); // kept
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 64; ++x) {
            red.set(x, y, {255, 0, 0, 255});
        }
    }
    for (int y = 0; y < 5; ++y) {
        for (int x = 0; x < 3; ++x) {
            blue.set(x, y, {0, 0, 255, 255});
        }
    }
    const int red_layer = gl.renderer.add_texture(red, "red");
    const int blue_layer = gl.renderer.add_texture(blue, "blue");
    CHECK(gl.renderer.texture_count() == 2);
    FrameInput frame;
    frame.camera = top_down_camera();
    Material m;
    m.diffuse = glm::vec3(0.0f);
    m.ambient = glm::vec3(0.0f);
    m.emissive = glm::vec3(1.0f);
    m.texture_layer = red_layer;
    // Left half red (x < 0), right half blue: each plane scaled to a half.
    frame.draws.push_back(
        {plane, glm::scale(glm::translate(glm::mat4(1.0f), {-0.5f, 0, 0}), {0.5f, 1, 1}), m});
    m.texture_layer = blue_layer;
    frame.draws.push_back(
        {plane, glm::scale(glm::translate(glm::mat4(1.0f), {0.5f, 0, 0}), {0.5f, 1, 1}), m});
    const auto pixels = gl.render_hdr(frame);
    CHECK(gl.hdr_at(pixels, 4, 16) == glm::vec4(1, 0, 0, 1));
    CHECK(gl.hdr_at(pixels, 27, 16) == glm::vec4(0, 0, 1, 1));
}
