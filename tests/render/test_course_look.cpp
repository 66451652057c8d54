// The course look (render::Look::Course, course.vert/course.frag): OpenGL 2.1 fixed-function
// lighting per vertex, Gouraud-interpolated. Every expected value is the formula of course.vert
// evaluated here on the CPU at the mesh's vertices (in eye space, local viewer off), clamped per
// vertex and interpolated linearly across the triangle (the camera is orthographic, so
// perspective-correct interpolation is linear). Read from the HDR target as floats: the tolerance
// 2e-3 covers half-float rounding (relative 2^-11) on values up to 1.

#include "gl_fixture.hpp"

#include <algorithm>
#include <array>

using namespace orrery::render;
using namespace orrery::render::testing;

namespace {

const ViewOptions course_view{.look = Look::Course};

// The fixed-function colour of a vertex at world `p` with world normal `n` (the plane's +Y),
// point and spot lights with constant attenuation 1 and white diffuse and specular.
struct Fixed {
    const FrameInput& frame;
    const Material& m;

    [[nodiscard]] glm::vec3 at(glm::vec3 world_p) const {
        const glm::mat4& view = frame.camera.view;
        const glm::vec3 p = glm::vec3(view * glm::vec4(world_p, 1.0f));
        const glm::vec3 n = glm::normalize(glm::mat3(view) * glm::vec3(0, 1, 0));
        glm::vec3 c = m.emissive + frame.ambient_light * m.ambient;
        const auto terms = [&](glm::vec3 l, const LightColors& colors) {
            glm::vec3 t = colors.ambient * m.ambient;
            const float n_dot_l = glm::dot(n, l);
            if (n_dot_l > 0.0f) {
                const glm::vec3 h = glm::normalize(l + glm::vec3(0, 0, 1));
                const float s = m.shininess > 0.0f
                                    ? std::pow(std::max(glm::dot(n, h), 0.0f), m.shininess)
                                    : 1.0f;
                t += n_dot_l * colors.diffuse * m.diffuse + s * colors.specular * m.specular;
            }
            return t;
        };
        for (const PointLight& light : frame.point_lights) {
            const glm::vec3 to_light = glm::vec3(view * glm::vec4(light.position, 1.0f)) - p;
            c += terms(glm::normalize(to_light), light.colors);
        }
        for (const DirectionalLight& light : frame.directional_lights) {
            c += terms(glm::normalize(glm::mat3(view) * light.direction), light.colors);
        }
        for (const SpotLight& light : frame.spot_lights) {
            const glm::vec3 to_light = glm::vec3(view * glm::vec4(light.position, 1.0f)) - p;
            const glm::vec3 l = glm::normalize(to_light);
            const glm::vec3 axis = glm::normalize(glm::mat3(view) * light.direction);
            const bool inside = glm::dot(-l, axis) >= std::cos(glm::radians(light.outer_cutoff));
            c += inside ? terms(l, light.colors) : glm::vec3(0.0f);
        }
        return glm::clamp(c, 0.0f, 1.0f);
    }
};

// The Gouraud colour at world point q of the plane xz_plane(n): the triangle holding q (its
// quad split along the (i, j)-(i+1, j+1) diagonal, as xz_plane builds it), barycentric weights.
glm::vec3 gouraud(const Fixed& fixed, int n, glm::vec3 q) {
    const float cell = 2.0f / static_cast<float>(n);
    const float u = (q.x + 1.0f) / cell, v = (1.0f - q.z) / cell; // grid coordinates
    const int i = std::clamp(static_cast<int>(u), 0, n - 1);
    const int j = std::clamp(static_cast<int>(v), 0, n - 1);
    const float fu = u - static_cast<float>(i), fv = v - static_cast<float>(j);
    const auto vertex = [&](int a, int b) {
        return fixed.at(
            {-1.0f + cell * static_cast<float>(a), 0.0f, 1.0f - cell * static_cast<float>(b)});
    };
    if (fu >= fv) { // triangle (i, j), (i+1, j), (i+1, j+1)
        return (1.0f - fu) * vertex(i, j) + (fu - fv) * vertex(i + 1, j) +
               fv * vertex(i + 1, j + 1);
    }
    // triangle (i, j), (i+1, j+1), (i, j+1)
    return (1.0f - fv) * vertex(i, j) + fu * vertex(i + 1, j + 1) + (fv - fu) * vertex(i, j + 1);
}

// A unit cube at the origin seen from (3, 2.5, 4), 60 degrees, one plain draw.
FrameInput cube_frame(MeshId box) {
    FrameInput frame;
    frame.camera.view = glm::lookAt(glm::vec3(3, 2.5f, 4), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 20.0f);
    frame.draws.push_back({box, glm::mat4(1.0f), Material{}});
    return frame;
}

// The pixels that are not black.
std::vector<bool> coverage(const Image& image) {
    std::vector<bool> mask;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
        mask.push_back(image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2] > 0);
    }
    return mask;
}

} // namespace

TEST_CASE("course look: a point light is lit per vertex and interpolated (Gouraud)") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(1), "plane");
    Material material;
    material.diffuse = {0.6f, 0.4f, 0.2f};
    material.ambient = {0.1f, 0.2f, 0.3f};
    material.specular = {0.3f, 0.3f, 0.3f};
    material.emissive = {0.05f, 0.0f, 0.0f};
    material.shininess = 20.0f;
    FrameInput frame = plane_frame(plane, material, glm::vec3(0.2f));
    PointLight light;
    light.position = {0.4f, 0.6f, 0.2f};
    light.colors.ambient = glm::vec3(0.1f);
    frame.point_lights.push_back(light);
    const auto pixels = gl.render_hdr(frame, course_view);
    const Fixed fixed{frame, material};
    for (const auto& [x, y] : {std::pair{16, 16}, std::pair{3, 9}, std::pair{25, 30},
                               std::pair{28, 4}, std::pair{10, 20}}) {
        check_rgb(gl.hdr_at(pixels, x, y), gouraud(fixed, 1, pixel_on_plane(x, y, gl.size)),
                  "pixel " + std::to_string(x) + "," + std::to_string(y));
    }
    // Under the light, per-fragment lighting would be far brighter than the corners' blend:
    // the picture is per vertex, not per fragment.
    const glm::vec3 under = pixel_on_plane(22, 19, gl.size);
    const float per_fragment = fixed.at(under).g;
    CHECK(per_fragment - gl.hdr_at(pixels, 22, 19).g > 0.1f);
}

TEST_CASE("course look: a hard-cutoff spot lights only the vertices inside its cone, ambient "
          "included, and smears across the triangles") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(2), "plane"); // vertices 1 apart
    Material material;
    material.diffuse = {0.8f, 0.6f, 0.4f};
    material.ambient = {0.5f, 0.5f, 0.5f};
    FrameInput frame = plane_frame(plane, material, glm::vec3(0.2f));
    frame.ambient_light = glm::vec3(0.0f);
    SpotLight spot;
    spot.position = {0.0f, 1.0f, 0.0f};
    spot.direction = {0.0f, -1.0f, 0.0f};
    spot.inner_cutoff = spot.outer_cutoff = 30.0f; // the centre vertex in, the others (45°) out
    spot.colors.ambient = glm::vec3(0.2f);         // multiplied by the spot factor too
    frame.spot_lights.push_back(spot);
    const auto pixels = gl.render_hdr(frame, course_view);
    const Fixed fixed{frame, material};
    const glm::vec3 centre = fixed.at({0, 0, 0});
    check_rgb(glm::vec4(centre, 1.0f), glm::vec3(0.1f) + material.diffuse, "centre vertex");
    CHECK(fixed.at({1, 0, 0}) == glm::vec3(0.0f));
    for (const auto& [x, y] : {std::pair{16, 16}, std::pair{20, 16}, std::pair{16, 9},
                               std::pair{13, 21}, std::pair{2, 2}}) {
        check_rgb(gl.hdr_at(pixels, x, y), gouraud(fixed, 2, pixel_on_plane(x, y, gl.size)),
                  "pixel " + std::to_string(x) + "," + std::to_string(y));
    }
    // Half-way to a dark vertex, half the centre's colour; the corners are black.
    const glm::vec4 corner = gl.hdr_at(pixels, 0, 0);
    CHECK(corner.r < rgb_tolerance);
}

TEST_CASE("course look: directional light unattenuated, display colours, texture modulates, "
          "output clamped") {
    GlFixture gl(16);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(1), "plane");
    Image texel(4, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            texel.set(x, y, {128, 64, 200, 255});
        }
    }
    const int layer = gl.renderer.add_texture(texel, "flat");
    Material material;
    material.diffuse = {0.5f, 0.5f, 0.5f};
    material.ambient = {0.0f, 0.0f, 0.0f};
    material.texture_layer = layer;
    FrameInput frame = plane_frame(plane, material, glm::vec3(0.2f));
    frame.ambient_light = glm::vec3(0.0f);
    // cos 60° = 0.5, far away or near makes no difference to a directional light.
    frame.directional_lights.push_back(
        {{std::sin(glm::radians(60.0f)) * 5.0f, std::cos(glm::radians(60.0f)) * 5.0f, 0.0f}, {}});
    const auto pixels = gl.render_hdr(frame, course_view);
    // The texel's file value / 255 multiplies the lit colour (GL_MODULATE), not its linear value.
    const glm::vec3 expected = 0.25f * glm::vec3(128.0f, 64.0f, 200.0f) / 255.0f;
    check_rgb(gl.hdr_at(pixels, 3, 3), expected, "(3,3)");
    check_rgb(gl.hdr_at(pixels, 12, 9), expected, "(12,9)");

    // An emissive 1 plus light clamps to exactly 1 per channel before the texture.
    frame.draws[0].material.emissive = glm::vec3(1.0f);
    frame.draws[0].material.texture_layer = -1;
    const auto clamped = gl.render_hdr(frame, course_view);
    check_rgb(gl.hdr_at(clamped, 8, 8), glm::vec3(1.0f), "clamped");
}

TEST_CASE("course look: textures are sampled from level 0 with GL_LINEAR, no mipmaps") {
    // A one-texel checker three times finer than the 16-pixel picture: the course's engine
    // sampled level 0 (GL_LINEAR minification), so single texels show and neighbouring pixels
    // differ by up to the full contrast; mipmapped (the modern look) the checker averages out.
    GlFixture gl(16);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(1), "plane");
    Image checker(48, 48);
    for (int y = 0; y < 48; ++y) {
        for (int x = 0; x < 48; ++x) {
            const std::uint8_t v = (x + y) % 2 == 0 ? 0 : 255;
            checker.set(x, y, {v, v, v, 255});
        }
    }
    Material material;
    material.emissive = glm::vec3(1.0f); // lit colour 1: the fragment is the texel
    material.texture_layer = gl.renderer.add_texture(checker, "checker");
    const FrameInput frame = plane_frame(plane, material, glm::vec3(0.2f));
    const auto spread = [&](const ViewOptions& view) {
        const auto pixels = gl.render_hdr(frame, view);
        float lo = 1.0f, hi = 0.0f;
        for (int y = 4; y < 12; ++y) {
            for (int x = 4; x < 12; ++x) {
                lo = std::min(lo, gl.hdr_at(pixels, x, y).r);
                hi = std::max(hi, gl.hdr_at(pixels, x, y).r);
            }
        }
        return hi - lo;
    };
    CHECK(spread(course_view) > 0.5f);
    CHECK(spread(ViewOptions{}) < 0.2f);
}

TEST_CASE("course look: wireframes, axes and the explode view draw as in the modern look") {
    GlFixture gl(48);
    FrameInput frame = cube_frame(gl.renderer.add_mesh(cube(), "cube"));
    ViewOptions wire{.wireframe = true, .axes = true};
    const Image modern = gl.render_image(frame, wire);
    wire.look = Look::Course;
    CHECK(gl.render_image(frame, wire) == modern);

    // Exploded, the course look covers exactly the pixels the modern look covers (the same
    // geometry stage), and not those of the unexploded cube.
    frame.directional_lights.push_back({{0.3f, 1.0f, 0.5f}, {}});
    ViewOptions exploded{.explode = 0.4f};
    const auto modern_exploded = coverage(gl.render_image(frame, exploded));
    exploded.look = Look::Course;
    const auto course_exploded = coverage(gl.render_image(frame, exploded));
    CHECK(course_exploded == modern_exploded);
    CHECK(course_exploded != coverage(gl.render_image(frame, course_view)));
}

TEST_CASE("course look: no shadow pass, whatever the lights ask (fixed-function GL had none)") {
    GlFixture gl(32);
    FrameInput frame = cube_frame(gl.renderer.add_mesh(cube(), "cube"));
    frame.point_lights.push_back({{2.0f, 3.0f, 1.0f}, {}, {1, 0, 0}});
    frame.directional_lights.push_back({{0.3f, 1.0f, 0.5f}, {}});
    FrameInput shadowed = frame;
    shadowed.point_lights[0].shadows = true;
    shadowed.directional_lights[0].shadows = true;
    // The modern look draws the maps these lights ask for: a cube of six faces and one map.
    (void)gl.render_image(shadowed, {});
    REQUIRE(gl.renderer.stats().shadow_maps == 7);
    // The course look samples none, so it draws none, and its picture is the unshadowed one.
    const Image unshadowed = gl.render_image(frame, course_view);
    CHECK(gl.render_image(shadowed, course_view) == unshadowed);
    CHECK(gl.renderer.stats().shadow_maps == 0);
    CHECK(gl.renderer.stats().shadow_triangles == 0);
}

TEST_CASE("explode moves a mirrored draw's triangles outwards, as an unmirrored one's") {
    // The cube is symmetric under x -> -x: drawn through scale(-1, 1, 1) it is the same
    // triangles wound clockwise, so its exploded faces must cover the same pixels. Before the
    // geometry stage took the mirroring into account they moved inwards (a smaller picture).
    GlFixture gl(48);
    FrameInput frame = cube_frame(gl.renderer.add_mesh(cube(), "cube"));
    frame.directional_lights.push_back({{0.3f, 1.0f, 0.5f}, {}});
    for (const Look look : {Look::Modern, Look::Course}) {
        CAPTURE(static_cast<int>(look));
        const ViewOptions exploded{.look = look, .explode = 0.4f};
        frame.draws[0].world = glm::mat4(1.0f);
        const auto plain = coverage(gl.render_image(frame, exploded));
        frame.draws[0].world = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
        const auto mirrored = coverage(gl.render_image(frame, exploded));
        CHECK(std::count(plain.begin(), plain.end(), true) > 100);
        CHECK(mirrored == plain);
    }
}
