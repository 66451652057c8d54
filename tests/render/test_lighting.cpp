// Pixel values computed from the lighting formulas (docs/rendering.md), read from the HDR target
// as floats, so the only error is half-float rounding (relative 2^-11) and interpolation across
// the triangles; the tolerance 2e-3 covers both on values below ~1.

#include "gl_fixture.hpp"

#include <algorithm>

#include <orrery/render/color.hpp>

using namespace orrery::render;
using namespace orrery::render::testing;

TEST_CASE("a directional light on a plane gives ambient + diffuse * cos(theta)") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    Material material;
    material.diffuse = {0.6f, 0.4f, 0.2f};
    material.ambient = {0.05f, 0.1f, 0.15f};
    FrameInput frame = plane_frame(plane, material);
    // 60 degrees from the normal (towards the light): cos = 0.5. Not unit on purpose.
    const glm::vec3 towards_light{std::sin(glm::radians(60.0f)) * 2.0f,
                                  std::cos(glm::radians(60.0f)) * 2.0f, 0.0f};
    frame.directional_lights.push_back({towards_light, {}});
    const auto pixels = gl.render_hdr(frame);
    const glm::vec3 expected = material.ambient + material.diffuse * 0.5f;
    check_rgb(gl.hdr_at(pixels, 5, 5), expected, "(5,5)");
    check_rgb(gl.hdr_at(pixels, 20, 27), expected, "(20,27)");

    // A light below the plane leaves only the ambient term (no diffuse, no specular).
    frame.directional_lights[0].direction = {0.0f, -1.0f, 0.3f};
    frame.draws[0].material.specular = glm::vec3(1.0f);
    const auto below = gl.render_hdr(frame);
    check_rgb(gl.hdr_at(below, 16, 16), material.ambient, "light below");
}

TEST_CASE("a point light is attenuated by 1 / (c + l d + q d^2) at a known distance") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(4), "plane");
    Material material;
    material.diffuse = {0.9f, 0.7f, 0.5f};
    material.ambient = {0.0f, 0.0f, 0.0f};
    FrameInput frame = plane_frame(plane, material);
    PointLight light;
    light.position = {0.0f, 0.5f, 0.0f};
    light.attenuation = {1.0f, 0.5f, 2.0f};
    light.colors.ambient = glm::vec3(0.1f); // attenuated with the rest
    frame.point_lights.push_back(light);
    frame.draws[0].material.ambient = glm::vec3(0.4f);
    frame.ambient_light = glm::vec3(0.0f);
    const auto pixels = gl.render_hdr(frame);
    for (const auto& [x, y] : {std::pair{16, 16}, std::pair{3, 9}, std::pair{25, 30}}) {
        const glm::vec3 p = pixel_on_plane(x, y, gl.size);
        const glm::vec3 to_light = light.position - p;
        const float d = glm::length(to_light);
        const float cos_theta = to_light.y / d;
        const float att = 1.0f / (1.0f + 0.5f * d + 2.0f * d * d);
        const glm::vec3 expected = (0.1f * 0.4f + material.diffuse * cos_theta) * att;
        check_rgb(gl.hdr_at(pixels, x, y), expected,
                  "pixel " + std::to_string(x) + "," + std::to_string(y));
    }
}

TEST_CASE("a spot light is full inside its inner cone, fades to the outer cone, dark beyond") {
    GlFixture gl(64);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(8), "plane");
    Material material;
    material.diffuse = {0.5f, 0.5f, 0.5f};
    material.ambient = {0.2f, 0.0f, 0.0f};
    FrameInput frame = plane_frame(plane, material);
    frame.ambient_light = glm::vec3(0.0f);
    SpotLight spot;
    spot.position = {0.0f, 1.0f, 0.0f};
    spot.direction = {0.0f, -1.0f, 0.0f};
    spot.inner_cutoff = 20.0f;
    spot.outer_cutoff = 40.0f;
    spot.colors.ambient = glm::vec3(1.0f); // the spot's ambient ignores the cone
    frame.spot_lights.push_back(spot);
    const auto pixels = gl.render_hdr(frame);
    const float cos_inner = std::cos(glm::radians(20.0f));
    const float cos_outer = std::cos(glm::radians(40.0f));
    int inside = 0, edge = 0, outside = 0;
    for (int y = 1; y < gl.size; y += 3) {
        for (int x = 1; x < gl.size; x += 3) {
            const glm::vec3 p = pixel_on_plane(x, y, gl.size);
            const glm::vec3 to_light = spot.position - p;
            const float d = glm::length(to_light);
            const float cos_angle = to_light.y / d; // angle between the axis (-Y) and light->p
            const float intensity =
                std::clamp((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0f, 1.0f);
            // Skip pixels right at the cone boundaries, where interpolation across the coarse
            // triangles does not matter but the clamp's kink does.
            if (std::abs(cos_angle - cos_inner) < 0.01f ||
                std::abs(cos_angle - cos_outer) < 0.01f) {
                continue;
            }
            (intensity >= 1.0f ? inside : intensity <= 0.0f ? outside : edge) += 1;
            const glm::vec3 expected = material.ambient + material.diffuse * cos_angle * intensity;
            check_rgb(gl.hdr_at(pixels, x, y), expected,
                      "pixel " + std::to_string(x) + "," + std::to_string(y));
        }
    }
    // Every regime was actually sampled.
    CHECK(inside > 10);
    CHECK(edge > 10);
    CHECK(outside > 10);
}

TEST_CASE("a hard-edged spot (inner == outer) lights exactly inside its cutoff") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    Material material;
    material.diffuse = glm::vec3(1.0f);
    material.ambient = glm::vec3(0.0f);
    FrameInput frame = plane_frame(plane, material);
    SpotLight spot;
    spot.position = {0.0f, 1.0f, 0.0f};
    spot.direction = {0.0f, -2.0f, 0.0f};
    spot.inner_cutoff = spot.outer_cutoff = 30.0f;
    frame.spot_lights.push_back(spot);
    const auto pixels = gl.render_hdr(frame);
    // The lit disc has radius tan(30) = 0.577: the centre is lit, a corner is dark.
    CHECK(gl.hdr_at(pixels, 16, 16).r > 0.99f);
    CHECK(gl.hdr_at(pixels, 2, 2).r == doctest::Approx(0.0f));
}

TEST_CASE("an emissive-only object shows exactly its emissive colour") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    Material material;
    material.diffuse = glm::vec3(0.0f);
    material.ambient = glm::vec3(0.0f);
    material.emissive = {0.25f, 0.5f, 1.5f}; // HDR: above 1 survives in the RGBA16F target
    FrameInput frame = plane_frame(plane, material);
    frame.point_lights.push_back({{0, 1, 0}, {}, {}});
    const auto pixels = gl.render_hdr(frame);
    check_rgb(gl.hdr_at(pixels, 10, 20), material.emissive, "emissive");
    // And the background stays the clear colour.
    FrameInput empty = frame;
    empty.draws.clear();
    const auto background = gl.render_hdr(empty);
    check_rgb(gl.hdr_at(background, 10, 20), glm::vec3(0.0f), "background");
}

TEST_CASE("specular follows Blinn-Phong with a local viewer: (n.h)^shininess") {
    GlFixture gl(32);
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    Material material;
    material.diffuse = glm::vec3(0.0f);
    material.ambient = glm::vec3(0.0f);
    material.specular = {1.0f, 0.5f, 0.25f};
    material.shininess = 8.0f;
    FrameInput frame = plane_frame(plane, material);
    const glm::vec3 eye{0.0f, 3.0f, 0.0f}; // top_down_camera()
    for (const float degrees : {0.0f, 60.0f}) {
        const glm::vec3 l{std::sin(glm::radians(degrees)), std::cos(glm::radians(degrees)), 0.0f};
        frame.directional_lights = {{l, {}}};
        const auto pixels = gl.render_hdr(frame);
        for (const auto& [x, y] : {std::pair{7, 7}, std::pair{16, 16}, std::pair{28, 3}}) {
            // The view vector points from the surface to the eye (the eye is the view-space
            // origin), not along the view axis, even under an orthographic projection.
            const glm::vec3 p = pixel_on_plane(x, y, gl.size);
            const glm::vec3 h = glm::normalize(l + glm::normalize(eye - p));
            const float s = std::pow(h.y, 8.0f);
            check_rgb(gl.hdr_at(pixels, x, y), material.specular * s,
                      std::to_string(degrees) + " degrees, pixel " + std::to_string(x) + "," +
                          std::to_string(y));
        }
    }
    // Shininess 0 means (n.h)^0 = 1 wherever the light reaches (as fixed-function GL).
    frame.draws[0].material.shininess = 0.0f;
    check_rgb(gl.hdr_at(gl.render_hdr(frame), 9, 9), material.specular, "shininess 0");
}

TEST_CASE("a texture's texel shows at its UV, sRGB-decoded, lit, and re-encoded by the resolve") {
    GlFixture gl(60, RendererOptions{4});
    const MeshId plane = gl.renderer.add_mesh(xz_plane(), "plane");
    // A 4x4 texture of distinct colours; row 0 (top of the image) is v in [0.75, 1].
    Image texture(4, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            texture.set(x, y,
                        {static_cast<std::uint8_t>(40 + 60 * x),
                         static_cast<std::uint8_t>(30 + 70 * y),
                         static_cast<std::uint8_t>(200 - 20 * x - 20 * y), 255});
        }
    }
    const int layer = gl.renderer.add_texture(texture, "grid");
    CHECK(layer == 0);
    Material material;
    material.diffuse = glm::vec3(0.0f);
    material.ambient = glm::vec3(1.0f); // ambient light 1: the lit colour is exactly the texel
    material.texture_layer = layer;
    FrameInput frame = plane_frame(plane, material);
    const auto hdr = gl.render_hdr(frame);
    const Image image = gl.render_image(frame);
    // Pixel (x, y) of the top-down view sits at u = (x + .5) / 60, v = 1 - (y + .5) / 60. At 60 px
    // a 4-texel texture puts texel column tx's centre (u = (tx + .5) / 4) exactly on pixel
    // 15 tx + 7, so bilinear filtering returns the texel itself.
    for (int ty = 0; ty < 4; ++ty) {
        for (int tx = 0; tx < 4; ++tx) {
            const int px = 15 * tx + 7;
            const int py = 15 * ty + 7;
            const Image::Pixel texel = texture.at(tx, ty);
            // GL decodes sRGB8 texels to linear before filtering; the HDR target holds that
            // (half-float rounding: relative 2^-11).
            const glm::vec3 linear = srgb_to_linear(glm::vec3(texel.r, texel.g, texel.b) / 255.0f);
            const glm::vec4 got = gl.hdr_at(hdr, px, py);
            INFO("texel " << tx << "," << ty);
            CHECK(std::abs(got.r - linear.r) < rgb_tolerance);
            CHECK(std::abs(got.g - linear.g) < rgb_tolerance);
            CHECK(std::abs(got.b - linear.b) < rgb_tolerance);
            // The resolve's sRGB encode gives back the texel's bytes; +-1 for the half-float
            // and the 8-bit rounding.
            const Image::Pixel shown = image.at(px, py);
            CHECK(std::abs(int(shown.r) - int(texel.r)) <= 1);
            CHECK(std::abs(int(shown.g) - int(texel.g)) <= 1);
            CHECK(std::abs(int(shown.b) - int(texel.b)) <= 1);
        }
    }
}
