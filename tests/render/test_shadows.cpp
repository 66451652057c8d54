// Shadow maps: a small square occluder between a light and a plane darkens the plane where the
// analytic projection of the square falls (edges within 2 px) for a directional, a spot and a
// point light; the course's plane and a sphere lit without occluders show no acne; switching
// shadows off, or a frame without shadowed lights after a shadowed one, draws exactly the
// unshadowed picture; the camera's pass culls with shadows on while each map draws the casters
// in its frustum; unchanged maps are re-used, a drawn one clears only what its casters could
// have written; too many shadowed lights are refused.

#include "gl_fixture.hpp"

#include <cmath>
#include <functional>

#include <orrery/geometry/primitives.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::render::testing;

namespace {

constexpr int size = 128;

// The ground: the course's plane (side 2, facing +Y) seen from above by top_down_camera(), so
// column i shows x = -1 + 2 (i + 0.5) / size and row j shows z = -1 + 2 (j + 0.5) / size.
// The occluder: a square of side 0.4 centred above the origin at height h, facing up.
struct Setup {
    MeshId ground, square, sphere;
};

Setup add_meshes(Renderer& renderer) {
    return {renderer.add_mesh(geometry::plane(2.0f, 4), "ground"),
            renderer.add_mesh(geometry::plane(0.4f, 1), "occluder"),
            renderer.add_mesh(geometry::sphere(0.5f, 32, 16), "sphere")};
}

Material matte() {
    Material m;
    m.diffuse = glm::vec3(0.8f);
    m.ambient = glm::vec3(0.0f);
    return m;
}

FrameInput ground_and_square(const Setup& s, float h) {
    FrameInput frame;
    frame.camera = top_down_camera(3.0f);
    frame.ambient_light = glm::vec3(0.0f);
    frame.draws.push_back({s.ground, glm::mat4(1.0f), matte()});
    frame.draws.push_back(
        {s.square, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, h, 0.0f)), matte()});
    return frame;
}

// The shadowed picture over the unshadowed one, red channel: 1 lit, 0 in full shadow.
std::vector<float> light_ratio(GlFixture& gl, const FrameInput& frame) {
    ViewOptions off;
    off.shadows = false;
    const auto lit = gl.render_hdr(frame, off);
    const auto shadowed = gl.render_hdr(frame);
    std::vector<float> ratio(lit.size(), 1.0f);
    for (std::size_t i = 0; i < lit.size(); ++i) {
        ratio[i] = lit[i].r > 1e-4f ? shadowed[i].r / lit[i].r : 1.0f;
    }
    return ratio;
}

// Where `profile` (samples at pixel centres i + 0.5) crosses 0.5 between `from` and `to`
// (exclusive of `to`), in continuous pixel units; -1 when it does not.
float crossing(const std::function<float(int)>& profile, int from, int to) {
    const int step = to > from ? 1 : -1;
    for (int i = from; i != to; i += step) {
        const float a = profile(i);
        const float b = profile(i + step);
        if ((a - 0.5f) * (b - 0.5f) <= 0.0f && a != b) {
            return static_cast<float>(i) + 0.5f + static_cast<float>(step) * (a - 0.5f) / (a - b);
        }
    }
    return -1.0f;
}

float pixel_of(float world) {
    return (world + 1.0f) * 0.5f * static_cast<float>(size);
}

// Checks the shadow is dark inside and has its edges where the analytic square [x0, x1] x [z0, z1]
// puts them: along the row through z = zc (left edge x0) and the column through x = xc (edges z0,
// z1). `right_visible`: x1's edge is not hidden under the occluder seen from above.
void check_shadow(const std::vector<float>& ratio, float x0, float x1, float z0, float z1,
                  bool right_visible) {
    const float xc = 0.5f * (x0 + x1);
    const float zc = 0.5f * (z0 + z1);
    const int row = static_cast<int>(pixel_of(zc));
    const int column = static_cast<int>(pixel_of(xc));
    const auto at = [&](int x, int y) { return ratio[static_cast<std::size_t>(y * size + x)]; };
    CHECK(at(column, row) < 0.05f); // dark inside
    CHECK(at(2, 2) > 0.95f);        // lit far away
    const auto along_row = [&](int x) { return at(x, row); };
    const auto along_column = [&](int y) { return at(column, y); };
    INFO("edges: x " << x0 << " .. " << x1 << ", z " << z0 << " .. " << z1);
    CHECK(std::abs(crossing(along_row, column, 0) - pixel_of(x0)) <= 2.0f);
    if (right_visible) {
        CHECK(std::abs(crossing(along_row, column, size - 1) - pixel_of(x1)) <= 2.0f);
    }
    CHECK(std::abs(crossing(along_column, row, 0) - pixel_of(z0)) <= 2.0f);
    CHECK(std::abs(crossing(along_column, row, size - 1) - pixel_of(z1)) <= 2.0f);
}

} // namespace

TEST_CASE("a directional light's shadow of a square falls where the projection puts it") {
    GlFixture gl(size);
    const Setup s = add_meshes(gl.renderer);
    // Light from (1, 1, 0): a point at height h = 0.5 falls 0.5 towards -X. The square
    // [-0.2, 0.2]^2 casts [-0.7, -0.3] x [-0.2, 0.2], clear of the square seen from above.
    FrameInput frame = ground_and_square(s, 0.5f);
    frame.directional_lights.push_back({{1.0f, 1.0f, 0.0f}, {}, true});
    const auto ratio = light_ratio(gl, frame);
    check_shadow(ratio, -0.7f, -0.3f, -0.2f, 0.2f, true);
    CHECK(gl.renderer.stats().shadow_maps == 1);
}

TEST_CASE("a spot light's and a point light's shadows follow the central projection") {
    GlFixture gl(size);
    const Setup s = add_meshes(gl.renderer);
    // From L = (1, 3, 0) through the square's edges at height 0.75 to the ground: scale
    // 3 / (3 - 0.75) = 4/3 about L. x: 1 + 4/3 (-1.2) = -0.6 and 1 + 4/3 (-0.8) = -0.067
    // (under the square, seen from above); z: +-0.2 * 4/3 = +-0.267.
    const glm::vec3 light(1.0f, 3.0f, 0.0f);
    SUBCASE("spot") {
        FrameInput frame = ground_and_square(s, 0.75f);
        SpotLight spot;
        spot.position = light;
        spot.direction = glm::vec3(-0.3f, 0.0f, 0.0f) - light;
        spot.inner_cutoff = spot.outer_cutoff = 45.0f;
        spot.shadows = true;
        frame.spot_lights.push_back(spot);
        check_shadow(light_ratio(gl, frame), -0.6f, -1.0f / 15.0f, -0.8f / 3.0f, 0.8f / 3.0f,
                     false);
    }
    SUBCASE("point") {
        FrameInput frame = ground_and_square(s, 0.75f);
        frame.point_lights.push_back({light, {}, {}, true});
        check_shadow(light_ratio(gl, frame), -0.6f, -1.0f / 15.0f, -0.8f / 3.0f, 0.8f / 3.0f,
                     false);
        CHECK(gl.renderer.stats().shadow_maps == 6);
    }
}

TEST_CASE("no acne: the plane and a sphere lit by shadowed lights, steep to grazing") {
    GlFixture gl(size);
    const Setup s = add_meshes(gl.renderer);
    for (const glm::vec3 towards : {glm::vec3(0, 1, 0), glm::vec3(1, 1, 0.3f),
                                    glm::vec3(1, 0.25f, 0), glm::vec3(-0.3f, 0.1f, 1)}) {
        INFO("towards " << towards.x << ", " << towards.y << ", " << towards.z);
        for (int kind = 0; kind < 3; ++kind) {
            FrameInput frame;
            frame.camera = top_down_camera(3.0f);
            frame.ambient_light = glm::vec3(0.0f);
            frame.draws.push_back({s.ground, glm::mat4(1.0f), matte()});
            if (kind == 0) {
                frame.directional_lights.push_back({towards, {}, true});
            } else if (kind == 1) {
                SpotLight spot;
                spot.position = glm::normalize(towards) * 4.0f;
                spot.direction = -spot.position;
                spot.inner_cutoff = spot.outer_cutoff = 80.0f;
                spot.shadows = true;
                frame.spot_lights.push_back(spot);
            } else {
                frame.point_lights.push_back({glm::normalize(towards) * 4.0f, {}, {}, true});
            }
            INFO("kind " << kind);
            const auto ratio = light_ratio(gl, frame);
            int darker = 0;
            for (const float r : ratio) {
                darker += r < 0.999f ? 1 : 0;
            }
            CHECK(darker == 0);

            // A sphere alone: its lit side (n . l > 0.1) keeps all its light.
            frame.draws.clear();
            frame.draws.push_back({s.sphere, glm::mat4(1.0f), matte()});
            const auto sphere_ratio = light_ratio(gl, frame);
            const auto lit = [&] {
                ViewOptions off;
                off.shadows = false;
                return gl.render_hdr(frame, off);
            }();
            int acne = 0;
            for (std::size_t i = 0; i < lit.size(); ++i) {
                // 0.8 diffuse: n . l > 0.1 shows as more than 0.08.
                if (lit[i].r > 0.08f && sphere_ratio[i] < 0.99f) {
                    ++acne;
                }
            }
            CHECK(acne == 0);
        }
    }
}

TEST_CASE("without shadows the picture is exactly the unshadowed one, before and after") {
    const auto picture = [](bool shadowed_first, bool flags, bool switch_on) {
        GlFixture gl(size);
        const Setup s = add_meshes(gl.renderer);
        FrameInput frame = ground_and_square(s, 0.5f);
        frame.directional_lights.push_back({{1.0f, 1.0f, 0.0f}, {}, false});
        frame.point_lights.push_back({{0.5f, 2.0f, 0.5f}, {}, {1.0f, 0.2f, 0.0f}, false});
        if (shadowed_first) {
            FrameInput shadowed = frame;
            shadowed.directional_lights[0].shadows = true;
            shadowed.point_lights[0].shadows = true;
            (void)gl.render_hdr(shadowed);
        }
        frame.directional_lights[0].shadows = flags;
        frame.point_lights[0].shadows = flags;
        ViewOptions view;
        view.shadows = switch_on;
        const auto pixels = gl.render_hdr(frame, view);
        CHECK(gl.renderer.stats().shadow_maps == (flags && switch_on ? 7u : 0u));
        return pixels;
    };
    const auto plain = picture(false, false, true);
    CHECK(picture(true, false, true) == plain);  // a shadowed frame before leaves nothing behind
    CHECK(picture(false, true, false) == plain); // the switch off
    CHECK(picture(true, true, true) != plain);   // and the shadows do show when on
}

TEST_CASE("with a shadowed light the camera pass culls, a cube face draws only its casters") {
    GlFixture gl(size);
    const Setup s = add_meshes(gl.renderer);
    // The point light of the test above; a sphere far out along +X from it, outside the camera's
    // view and inside one cube face (+X) only.
    const glm::vec3 light(1.0f, 3.0f, 0.0f);
    FrameInput frame = ground_and_square(s, 0.75f);
    frame.point_lights.push_back({light, {}, {}, true});
    const auto without = gl.render_hdr(frame);
    const std::size_t shadow_triangles = gl.renderer.stats().shadow_triangles;
    const std::size_t sphere_triangles = 32u * 16u * 2u - 2u * 32u; // sphere(0.5, 32, 16)
    frame.draws.push_back(
        {s.sphere, glm::translate(glm::mat4(1.0f), light + glm::vec3(20.0f, 0.0f, 0.0f)), matte()});
    const auto with = gl.render_hdr(frame);
    const RenderStats& stats = gl.renderer.stats();
    CHECK(stats.objects_culled == 1);
    CHECK(stats.triangles_culled == sphere_triangles);
    CHECK(stats.shadow_triangles == shadow_triangles + sphere_triangles); // once, not 6 times
    CHECK(with == without);
    ViewOptions all;
    all.culling = false;
    CHECK(gl.render_hdr(frame, all) == without);
    CHECK(gl.renderer.stats().objects_culled == 0);
}

TEST_CASE("shadow maps are re-used while no light and no caster moves, redrawn when one does") {
    GlFixture gl(size);
    const Setup s = add_meshes(gl.renderer);
    const glm::vec3 light(1.0f, 3.0f, 0.0f);
    FrameInput frame = ground_and_square(s, 0.75f);
    frame.point_lights.push_back({light, {}, {}, true});
    frame.directional_lights.push_back({{0.3f, 1.0f, 0.2f}, {}, true});
    const auto first = gl.render_hdr(frame);
    CHECK(gl.renderer.stats().shadow_maps == 7);
    CHECK(gl.renderer.stats().shadow_maps_reused == 0);
    CHECK(gl.render_hdr(frame) == first);
    CHECK(gl.renderer.stats().shadow_maps_reused == 7);
    CHECK(gl.renderer.stats().shadow_draw_calls == 0);
    // The camera alone moves: the maps stay, and the picture is a fresh renderer's.
    FrameInput turned = frame;
    turned.camera.view = glm::rotate(frame.camera.view, 0.3f, glm::vec3(0.0f, 1.0f, 0.0f));
    const auto reused = gl.render_hdr(turned);
    CHECK(gl.renderer.stats().shadow_maps_reused == 7);
    // A fresh renderer's picture (its own context, current until it is gone).
    const auto fresh_picture = [&](const FrameInput& f) {
        std::vector<glm::vec4> pixels;
        {
            GlFixture fresh(size);
            (void)add_meshes(fresh.renderer);
            pixels = fresh.render_hdr(f);
        }
        gl.context.make_current();
        return pixels;
    };
    CHECK(fresh_picture(turned) == reused);
    // The occluder moves: every map is drawn again, and the shadow with it.
    FrameInput moved = frame;
    moved.draws[1].world = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 0.75f, 0.0f));
    const auto redrawn = gl.render_hdr(moved);
    CHECK(gl.renderer.stats().shadow_maps_reused == 0);
    CHECK(redrawn != first);
    CHECK(fresh_picture(moved) == redrawn);
}

TEST_CASE("a caster wholly facing away from the light inside it casts nothing, empty faces "
          "stay cleared") {
    GlFixture gl(size);
    const Setup s = add_meshes(gl.renderer);
    const MeshId ring = gl.renderer.add_mesh(geometry::torus(0.3f, 0.4f, 16, 8), "ring");
    // The point light of the tests above, 3 above the ground: its casters are below it, so
    // the faces looking up and sideways (4 of the 6, by the casters' bounding spheres) are empty.
    const glm::vec3 light(1.0f, 3.0f, 0.0f);
    FrameInput frame = ground_and_square(s, 0.75f);
    frame.point_lights.push_back({light, {}, {}, true});
    const auto without = gl.render_hdr(frame);
    const RenderStats base = gl.renderer.stats();
    CHECK(base.shadow_maps == 6);
    CHECK(base.shadow_maps_empty == 4);
    // A sun around the light (the sphere, 0.5 wide, scaled 0.4) is seen from behind by it
    // everywhere: no triangle of it in any face, and the empty faces stay empty and undrawn.
    const glm::mat4 around = glm::scale(glm::translate(glm::mat4(1.0f), light), glm::vec3(0.4f));
    frame.draws.push_back({s.sphere, around, matte()});
    CHECK(gl.render_hdr(frame) == without); // the sun is at the camera's height, unseen
    CHECK(gl.renderer.stats().shadow_triangles == base.shadow_triangles);
    CHECK(gl.renderer.stats().shadow_maps_empty == 4);
    // Mirrored, the same sphere still faces away from the light (the passes cull mirrored draws
    // by their clockwise winding); inside out (its triangles reversed, as a mesh) it would not.
    // The casters are those of the frame before: the maps are kept, not even redrawn.
    frame.draws.back().world = glm::scale(around, glm::vec3(-1.0f, 1.0f, 1.0f));
    CHECK(gl.render_hdr(frame) == without);
    CHECK(gl.renderer.stats().shadow_maps_reused == 6);
    geometry::MeshData inside_out = geometry::sphere(0.5f, 32, 16);
    for (std::size_t t = 0; t < inside_out.indices.size(); t += 3) {
        std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);
    }
    frame.draws.back() = {gl.renderer.add_mesh(inside_out, "inside out"), around, matte()};
    (void)gl.render_hdr(frame);
    const std::size_t sphere_triangles = 32u * 16u * 2u - 2u * 32u;
    CHECK(gl.renderer.stats().shadow_triangles >= base.shadow_triangles + 6 * sphere_triangles);
    CHECK(gl.renderer.stats().shadow_maps_empty == 0);
    // A ring around the light is not convex around it: its inner faces cast.
    frame.draws.back() = {ring, glm::translate(glm::mat4(1.0f), light), matte()};
    (void)gl.render_hdr(frame);
    CHECK(gl.renderer.stats().shadow_triangles > base.shadow_triangles);
    // Without the ring those faces are empty again: cleared once more, then left; the picture
    // is the first one, and after the occluder moves a fresh renderer's.
    frame.draws.pop_back();
    CHECK(gl.render_hdr(frame) == without);
    CHECK(gl.renderer.stats().shadow_maps_empty == 4);
    frame.draws[1].world = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 0.75f, 0.0f));
    const auto moved = gl.render_hdr(frame);
    CHECK(gl.renderer.stats().shadow_maps_empty == 4);
    CHECK(gl.renderer.stats().shadow_maps_reused == 0);
    std::vector<glm::vec4> fresh_pixels;
    {
        GlFixture fresh(size);
        (void)add_meshes(fresh.renderer);
        fresh_pixels = fresh.render_hdr(frame);
    }
    gl.context.make_current();
    CHECK(fresh_pixels == moved);
}

TEST_CASE("a drawn shadow map clears only where its casters of the frame before could reach") {
    constexpr int faces = 128; // the point light's cube faces, texels a side
    RendererOptions options;
    options.point_shadow_map_size = faces;
    GlFixture gl(size, options);
    const Setup s = add_meshes(gl.renderer);
    FrameInput frame = ground_and_square(s, 0.75f);
    frame.point_lights.push_back({{1.0f, 3.0f, 0.0f}, {}, {}, true});
    const auto fresh_picture = [&](const FrameInput& f) {
        std::vector<glm::vec4> pixels;
        {
            GlFixture fresh(size, options);
            (void)add_meshes(fresh.renderer);
            pixels = fresh.render_hdr(f);
        }
        gl.context.make_current();
        return pixels;
    };
    // A new cube holds zeros (everything in shadow): its first drawing clears all six faces.
    (void)gl.render_hdr(frame);
    const std::size_t face = static_cast<std::size_t>(faces) * faces;
    CHECK(gl.renderer.stats().shadow_texels_cleared == 6 * face);
    CHECK(gl.renderer.stats().shadow_maps_empty == 4);
    // The square moves away across the face below the light: what its depth and the ground's
    // could have reached is cleared (more than nothing, less than the two faces they are in),
    // and no shadow stays where the square was.
    frame.draws[1].world = glm::translate(glm::mat4(1.0f), glm::vec3(-0.6f, 0.75f, 0.5f));
    const auto moved = gl.render_hdr(frame);
    const std::size_t after_move = gl.renderer.stats().shadow_texels_cleared;
    CHECK(after_move > 0);
    CHECK(after_move < 2 * face);
    CHECK(fresh_picture(frame) == moved);
    // Without the square, and with the light moved a little (so the maps are drawn again):
    // the texels the square could have reached are cleared with the rest.
    frame.draws.pop_back();
    frame.point_lights[0].position.x = 1.01f;
    const auto without = gl.render_hdr(frame);
    CHECK(gl.renderer.stats().shadow_maps_reused == 0);
    CHECK(gl.renderer.stats().shadow_texels_cleared > 0);
    CHECK(gl.renderer.stats().shadow_texels_cleared < 2 * face);
    CHECK(fresh_picture(frame) == without);
}

TEST_CASE("more shadowed lights than shadow maps are refused") {
    GlFixture gl(16);
    const Setup s = add_meshes(gl.renderer);
    FrameInput frame = ground_and_square(s, 0.5f);
    for (int i = 0; i <= max_shadow_maps; ++i) {
        frame.directional_lights.push_back({{1.0f, 1.0f, float(i)}, {}, true});
    }
    const Status refused = gl.renderer.render(frame, {}, gl.hdr);
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message.find("cast shadows") != std::string::npos);
    ViewOptions off;
    off.shadows = false; // still refused: the frame asks for them
    CHECK_FALSE(gl.renderer.render(frame, off, gl.hdr).ok());
}
