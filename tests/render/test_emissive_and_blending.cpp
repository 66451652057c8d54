// Emissive textures and the order of blended draws, as pixel values computed from the formulas
// (renderer.hpp's Material), read from the HDR target as floats: the tolerance 2e-3 covers the
// half-float rounding (relative 2^-11 on values below ~1) and GL's sRGB8 decode against
// srgb_to_linear().

#include "gl_fixture.hpp"

#include <orrery/render/color.hpp>

using namespace orrery::render;
using namespace orrery::render::testing;

namespace {

Image flat(int side, Image::Pixel pixel) {
    Image image(side, side);
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            image.set(x, y, pixel);
        }
    }
    return image;
}

glm::vec3 linear(Image::Pixel p) {
    return srgb_to_linear(glm::vec3(p.r, p.g, p.b) / 255.0f);
}

// The xz_plane square with its back as triangles of their own (normals -Y), so it is seen from
// above and from below (the renderer culls back faces).
orrery::geometry::MeshData two_sided_plane() {
    orrery::geometry::MeshData mesh = xz_plane();
    const auto n = static_cast<std::uint32_t>(mesh.positions.size());
    const std::size_t triangles = mesh.indices.size();
    for (std::uint32_t i = 0; i < n; ++i) {
        mesh.positions.push_back(mesh.positions[i]);
        mesh.normals.push_back(-mesh.normals[i]);
        mesh.uvs.push_back(mesh.uvs[i]);
    }
    for (std::size_t t = 0; t < triangles; t += 3) {
        mesh.indices.insert(mesh.indices.end(), {mesh.indices[t] + n, mesh.indices[t + 2] + n,
                                                 mesh.indices[t + 1] + n});
    }
    return mesh;
}

} // namespace

TEST_CASE("an emissive texture: lit * diffuse texture + emissive factor * emissive texture") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    // Two sizes, so the two textures live in different texture arrays (two samplers bound).
    const Image::Pixel base_texel{128, 200, 64, 255};
    const Image::Pixel emissive_texel{255, 128, 32, 255};
    Material material;
    material.diffuse = glm::vec3(0.0f);
    material.ambient = {0.2f, 0.3f, 0.4f};
    material.emissive = {0.5f, 0.25f, 1.0f};
    material.texture_layer = gl.renderer.add_texture(flat(4, base_texel), "base");
    material.emissive_layer = gl.renderer.add_texture(flat(8, emissive_texel), "emissive");
    FrameInput frame = plane_frame(plane, material);
    const auto pixels = gl.render_hdr(frame);
    const glm::vec3 expected =
        material.ambient * linear(base_texel) + material.emissive * linear(emissive_texel);
    check_rgb(gl.hdr_at(pixels, 9, 21), expected, "with an emissive texture");
    check_rgb(gl.hdr_at(pixels, 25, 4), expected, "with an emissive texture");

    // Without an emissive texture the fixed-function rule: (lit + emissive) * texture.
    frame.draws[0].material.emissive_layer = -1;
    const auto modulated = gl.render_hdr(frame);
    check_rgb(gl.hdr_at(modulated, 9, 21),
              (material.ambient + material.emissive) * linear(base_texel), "without one");

    // An emissive texture alone (no diffuse texture) on an unlit surface: factor * texel.
    frame.draws[0].material.texture_layer = -1;
    frame.draws[0].material.emissive_layer = material.emissive_layer;
    frame.ambient_light = glm::vec3(0.0f);
    const auto alone = gl.render_hdr(frame);
    check_rgb(gl.hdr_at(alone, 16, 16), material.emissive * linear(emissive_texel),
              "emissive texture alone");

    // A layer that does not exist is refused like a bad texture_layer.
    frame.draws[0].material.emissive_layer = 2;
    const orrery::Status bad = gl.renderer.render(frame, {}, gl.hdr);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().message == "draw 0 names texture layer 2 but 2 are loaded");
}

TEST_CASE("blended draws are drawn back to front: two translucent squares seen from both sides") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(two_sided_plane(), "two-sided plane");
    // Emissive only (no light, no ambient): each square's colour is its emissive colour, its
    // alpha its opacity. Red at y = 0, blue at y = 1; the blue one submitted first.
    const auto translucent = [](glm::vec3 color, float opacity) {
        Material m;
        m.diffuse = glm::vec3(0.0f);
        m.ambient = glm::vec3(0.0f);
        m.emissive = color;
        m.alpha_mode = AlphaMode::Blend;
        m.opacity = opacity;
        return m;
    };
    const glm::vec3 red{1.0f, 0.0f, 0.0f};
    const glm::vec3 blue{0.0f, 0.0f, 1.0f};
    const float a_red = 0.6f;
    const float a_blue = 0.3f;
    const glm::vec3 clear{0.1f, 0.2f, 0.05f};
    FrameInput frame;
    frame.ambient_light = glm::vec3(0.0f);
    frame.clear_color = glm::vec4(clear, 1.0f);
    frame.draws.push_back({plane, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
                           translucent(blue, a_blue)});
    frame.draws.push_back({plane, glm::mat4(1.0f), translucent(red, a_red)});
    // Source-over, far first: c = a_near * near + (1 - a_near) * (a_far * far + (1 - a_far) bg).
    const auto over = [&](glm::vec3 near, float a_near, glm::vec3 far, float a_far) {
        return a_near * near + (1.0f - a_near) * (a_far * far + (1.0f - a_far) * clear);
    };

    // From above (y = 3) the blue square is in front: red must be drawn first although it was
    // submitted last.
    frame.camera = top_down_camera();
    const auto above = gl.render_hdr(frame);
    const glm::vec3 from_above = over(blue, a_blue, red, a_red);
    check_rgb(gl.hdr_at(above, 16, 16), from_above, "from above");
    check_rgb(gl.hdr_at(above, 3, 28), from_above, "from above");

    // From below (y = -3) the red square is in front: blue first, the submission order.
    frame.camera.view =
        glm::lookAt(glm::vec3(0.0f, -3.0f, 0.0f), glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f));
    const auto below = gl.render_hdr(frame);
    const glm::vec3 from_below = over(red, a_red, blue, a_blue);
    check_rgb(gl.hdr_at(below, 16, 16), from_below, "from below");

    // The two orders give different pictures (the test can tell a wrong order): the red
    // channel differs by (a_red - a_red * (1 - a_blue) ...) well above the tolerance.
    CHECK(std::abs(from_above.r - from_below.r) > 0.1f);

    // With instancing off (one draw per object) the order is the same.
    const auto separate = gl.render_hdr(frame, ViewOptions{.instancing = false});
    check_rgb(gl.hdr_at(separate, 16, 16), from_below, "from below, no instancing");
    frame.camera = top_down_camera();
    const auto separate_above = gl.render_hdr(frame, ViewOptions{.instancing = false});
    check_rgb(gl.hdr_at(separate_above, 16, 16), from_above, "from above, no instancing");
}

TEST_CASE("a blended draw over the sky: drawn after it, not covered by it") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    // One colour everywhere: the sky is that colour, decoded from sRGB, in every direction.
    const Image::Pixel sky_texel{60, 120, 240, 255};
    const Image sky = flat(16, sky_texel);
    gl.renderer.set_sky(std::span(&sky, 1));
    Material m;
    m.diffuse = glm::vec3(0.0f);
    m.ambient = glm::vec3(0.0f);
    m.emissive = {1.0f, 0.5f, 0.0f};
    m.alpha_mode = AlphaMode::Blend;
    m.opacity = 0.4f;
    FrameInput frame = plane_frame(plane, m, glm::vec3(0.0f));
    const auto pixels = gl.render_hdr(frame);
    // The square covers the whole view and leaves the depth at the far plane.
    check_rgb(gl.hdr_at(pixels, 16, 16), 0.4f * m.emissive + 0.6f * linear(sky_texel),
              "blended over the sky");
}
