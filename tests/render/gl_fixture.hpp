#pragma once
// Shared helpers for the GL tests: a headless context with a renderer, small hand-made meshes,
// and readback through the HDR target (exact floats) or the sRGB resolve (display bytes).

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <orrery/geometry/mesh.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/render/srgb_resolve.hpp>

namespace orrery::render::testing {

/// A square in the XZ plane at y = 0, side 2, centred, facing +Y, subdivided n x n, UV (0,0) at
/// (-1, ., 1) and (1,1) at (1, ., -1) (u along +X, v along -Z).
// A pixel read from an HDR target as floats against a colour computed from the formulas: each
// channel within 2e-3 (the interpolation across triangles and the float target's rounding, on
// values below ~1).
inline constexpr float rgb_tolerance = 2e-3f;

inline void check_rgb(glm::vec4 got, glm::vec3 expected, const std::string& where) {
    INFO(where << ": got (" << got.r << ", " << got.g << ", " << got.b << "), expected ("
               << expected.r << ", " << expected.g << ", " << expected.b << ")");
    CHECK(std::abs(got.r - expected.r) < rgb_tolerance);
    CHECK(std::abs(got.g - expected.g) < rgb_tolerance);
    CHECK(std::abs(got.b - expected.b) < rgb_tolerance);
}

inline geometry::MeshData xz_plane(int n = 1) {
    geometry::MeshData mesh;
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            const float u = static_cast<float>(i) / static_cast<float>(n);
            const float v = static_cast<float>(j) / static_cast<float>(n);
            mesh.positions.push_back({-1.0f + 2.0f * u, 0.0f, 1.0f - 2.0f * v});
            mesh.normals.push_back({0.0f, 1.0f, 0.0f});
            mesh.uvs.push_back({u, v});
        }
    }
    const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            // Counter-clockwise seen from +Y.
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return mesh;
}

/// An axis-aligned cube of side 2 centred at the origin, flat normals, 24 vertices, CCW outside.
inline geometry::MeshData cube() {
    geometry::MeshData mesh;
    const glm::vec3 normals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        // Two axes spanning the face, chosen so (a x b) = n.
        const glm::vec3 a = std::abs(n.y) > 0.5f ? glm::vec3(0, 0, n.y) : glm::vec3(-n.z, 0, n.x);
        const glm::vec3 b = glm::cross(n, a);
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        const glm::vec3 corner[4] = {n - a - b, n + a - b, n + a + b, n - a + b};
        for (int k = 0; k < 4; ++k) {
            mesh.positions.push_back(corner[k]);
            mesh.normals.push_back(n);
            mesh.uvs.push_back(uv[k]);
        }
        mesh.indices.insert(mesh.indices.end(),
                            {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

/// Looks straight down -Y at the XZ plane from height `h` with an orthographic projection
/// covering [-1, 1]^2: pixel columns run along +X, rows (top to bottom) along +Z.
inline Camera top_down_camera(float h = 3.0f) {
    Camera camera;
    camera.view = glm::lookAt(glm::vec3(0, h, 0), glm::vec3(0), glm::vec3(0, 0, -1));
    camera.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f);
    return camera;
}

/// A frame of one draw of `mesh` (identity world matrix) seen by top_down_camera(), under a
/// global ambient light `ambient` and no other light.
inline FrameInput plane_frame(MeshId mesh, const Material& material,
                              glm::vec3 ambient = glm::vec3(1.0f)) {
    FrameInput frame;
    frame.camera = top_down_camera();
    frame.ambient_light = ambient;
    frame.draws.push_back({mesh, glm::mat4(1.0f), material});
    return frame;
}

/// World position of the centre of pixel (x, y) of a size x size image seen by top_down_camera.
inline glm::vec3 pixel_on_plane(int x, int y, int size) {
    const float fx = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
    const float fy = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
    return {-1.0f + 2.0f * fx, 0.0f, -1.0f + 2.0f * fy};
}

struct GlFixture {
    explicit GlFixture(int size_ = 64, RendererOptions options = {})
        : size(size_), context(make_context(size_)), renderer(make_renderer(options)),
          hdr(make_target(size_, ColorFormat::Rgba16F, "hdr")),
          ldr(make_target(size_, ColorFormat::Rgba8, "ldr")), resolve(make_resolve()) {}

    /// Renders and returns the HDR colour as floats (rows top to bottom).
    std::vector<glm::vec4> render_hdr(const FrameInput& frame, const ViewOptions& view = {}) {
        const Status status = renderer.render(frame, view, hdr);
        REQUIRE_MESSAGE(status.ok(), status.error().describe());
        return hdr.read_float();
    }
    /// Renders, resolves to 8-bit sRGB and reads back.
    Image render_image(const FrameInput& frame, const ViewOptions& view = {}) {
        const Status status = renderer.render(frame, view, hdr);
        REQUIRE_MESSAGE(status.ok(), status.error().describe());
        const Status resolved = resolve.resolve(hdr, ldr.framebuffer(), size, size);
        REQUIRE_MESSAGE(resolved.ok(), resolved.error().describe());
        return ldr.read_rgba8();
    }
    glm::vec4 hdr_at(const std::vector<glm::vec4>& pixels, int x, int y) const {
        return pixels[static_cast<std::size_t>(y * size + x)];
    }

    int size;
    HeadlessContext context;
    Renderer renderer;
    RenderTarget hdr;
    RenderTarget ldr;
    SrgbResolve resolve;

private:
    static HeadlessContext make_context(int size) {
        auto context = HeadlessContext::create(size, size);
        REQUIRE_MESSAGE(context.ok(), context.error().describe());
        return std::move(context).value();
    }
    static Renderer make_renderer(const RendererOptions& options) {
        auto renderer = Renderer::create(options);
        REQUIRE_MESSAGE(renderer.ok(), renderer.error().describe());
        return std::move(renderer).value();
    }
    static RenderTarget make_target(int size, ColorFormat format, std::string label) {
        auto target = RenderTarget::create({.width = size,
                                            .height = size,
                                            .colors = {format},
                                            .depth = true,
                                            .linear_filter = false,
                                            .label = std::move(label)});
        REQUIRE_MESSAGE(target.ok(), target.error().describe());
        return std::move(target).value();
    }
    static SrgbResolve make_resolve() {
        auto resolve = SrgbResolve::create();
        REQUIRE_MESSAGE(resolve.ok(), resolve.error().describe());
        return std::move(resolve).value();
    }
};

} // namespace orrery::render::testing
