#pragma once
// The shadow pass of Renderer: one depth map per shadow-casting light, drawn before the meshes,
// and the uniform block (binding 1) through which shadows.frag finds them. Directional and spot
// lights share a 2D depth array (one layer each), point lights a cube-map depth array (one cube
// each).

#include <cstddef>
#include <functional>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/render/buffer.hpp>
#include <orrery/render/gl_object.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/render/shader.hpp>

namespace orrery::render::detail {

/// A sphere bounding everything drawn, world space.
struct Bounds {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};

class ShadowPass {
public:
    ShadowPass() = default;
    [[nodiscard]] static Result<ShadowPass> create(const RendererOptions& options);

    /// How many maps `frame` asks for (0 when `view.shadows` is off): 2D (directional + spot)
    /// and cube (point).
    static void count(const FrameInput& frame, const ViewOptions& view, int& maps_2d,
                      int& maps_cube);

    /// Draws the depth map of every shadowed light of `frame` (with `draw_objects()`, which
    /// draws every object once, its world matrix as instance attributes, and returns the draw
    /// calls it made) and fills the uniform block. Leaves the framebuffer binding to the caller.
    void render(const FrameInput& frame, const ViewOptions& view, const Bounds& bounds,
                const std::function<std::size_t()>& draw_objects, RenderStats& stats);
    /// Binds the block (binding 1) and the two map arrays (units 4 and 5) for the mesh pass.
    void bind() const;

private:
    void ensure_capacity(int maps_2d, int maps_cube);

    RendererOptions options_;
    Program depth_, linear_depth_;
    GlFramebuffer framebuffer_;
    GlTexture maps_2d_, maps_cube_;
    int capacity_2d_ = 0, capacity_cube_ = 0;
    Buffer block_;
    bool block_empty_ = true;
};

} // namespace orrery::render::detail
