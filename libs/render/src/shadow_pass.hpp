#pragma once
// The shadow pass of Renderer: one depth map per shadow-casting light, drawn before the meshes,
// and the uniform block (binding 1) through which shadows.frag finds them. Directional and spot
// lights share a 2D depth array (one layer each), point lights a cube-map depth array (one cube
// each).

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/render/buffer.hpp>
#include <orrery/render/culling.hpp>
#include <orrery/render/gl_object.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/render/shader.hpp>

namespace orrery::render::detail {

/// A sphere bounding everything drawn, world space.
struct Bounds {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};

// std140 mirror of the `Shadows` block in shadows.frag.
struct Map2DStd140 {
    glm::mat4 matrix;
    glm::vec4 origin, axis, params;
};
struct MapCubeStd140 {
    glm::vec4 position, params;
};
struct ShadowBlock {
    glm::mat4 view_to_world{1.0f};
    glm::ivec4 slots[max_lights_per_kind];
    Map2DStd140 maps_2d[max_shadow_maps];
    MapCubeStd140 maps_cube[max_shadow_maps];
};

/// Texels [x0, x1) x [y0, y1) of a depth map; empty when either side has none.
struct TexelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    [[nodiscard]] bool empty() const noexcept { return x1 <= x0 || y1 <= y0; }
    [[nodiscard]] std::size_t area() const noexcept {
        return empty() ? 0 : static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0);
    }
};

/// The texels of a size x size map that geometry inside `rect` can write: those whose centre or
/// whose point (an impostor of one texel) lies within it, and one more on every side; none for
/// an empty rect.
[[nodiscard]] TexelRect texel_rect(const NdcRect& rect, int size) noexcept;

class ShadowPass {
public:
    ShadowPass() = default;
    [[nodiscard]] static Result<ShadowPass> create(const RendererOptions& options);

    /// How many maps `frame` asks for (0 when `view.shadows` is off): 2D (directional + spot)
    /// and cube (point).
    static void count(const FrameInput& frame, const ViewOptions& view, int& maps_2d,
                      int& maps_cube);

    /// One depth map (a 2D layer, or one face of a point light's cube) to draw this frame.
    struct View {
        glm::mat4 view_projection{1.0f}; ///< world -> the map's clip space
        unsigned texture = 0;
        int layer = 0;
        int size = 0;
        bool linear = false; ///< distance to the light (spot, point), not the rasterised depth
        glm::vec3 light_position{0.0f};
        float inverse_far = 0.0f;
    };

    /// Plans the depth maps of every shadowed light of `frame` (none when `view.shadows` is
    /// off) and the uniform block that describes them: one View per 2D map and six per cube, in
    /// drawing order. The caller culls its casters against each view's frustum.
    [[nodiscard]] std::span<const View> prepare(const FrameInput& frame, const ViewOptions& view,
                                                const Bounds& bounds);
    /// Which of a view's casters draw_view() is to draw (each kind with its program bound).
    enum class Casters { Meshes, Impostors };
    /// Draws the views prepare() planned, each with `draw_view(index, Casters::Meshes)` then
    /// `draw_view(index, Casters::Impostors)` (which draw those casters of that view, their world
    /// matrices as instance attributes, and return the draw calls they made), or none of them when
    /// `reuse` (the maps already hold this frame's depths: neither the lights nor their casters
    /// moved), then writes the block. `cover(index)` bounds where that view's casters land
    /// (projected_rect() of their bounding spheres; empty: it has none, and is not drawn). A map is
    /// not cleared whole: each remembers the texels its last drawing could have written, and only
    /// those are cleared (glClearTexSubImage, all before the first draw), so a face no caster
    /// reaches is not touched at all while it stays empty, and the draws are scissored to their
    /// cover. A full 1024 x 1024 clear costs llvmpipe about 0.9 ms a face; the demo's casters cover
    /// a sixth of the four faces they are in. Leaves the framebuffer binding to the caller.
    void draw(const std::function<std::size_t(std::size_t, Casters)>& draw_view,
              const std::function<NdcRect(std::size_t)>& cover, bool reuse, RenderStats& stats);
    /// Binds the block (binding 1) and the two map arrays (units 4 and 5) for the mesh pass.
    void bind() const;
    /// Whether the frame prepare() planned has shadow maps (drawn or kept).
    [[nodiscard]] bool active() const noexcept { return !views_.empty(); }

private:
    void ensure_capacity(int maps_2d, int maps_cube);

    RendererOptions options_;
    Program depth_, linear_depth_, linear_points_;
    // One framebuffer per layer of maps_2d_ and maps_cube_, made with the texture: binding one
    // costs less under llvmpipe than attaching another layer to one framebuffer every view
    // (measured: about 0.3 ms of the demo's frame, its four cube faces).
    std::vector<GlFramebuffer> framebuffers_2d_, framebuffers_cube_;
    GlTexture maps_2d_, maps_cube_;
    int capacity_2d_ = 0, capacity_cube_ = 0;
    Buffer block_;
    bool block_empty_ = true;
    bool maps_new_ = true;
    // Per layer of maps_2d_ and maps_cube_: the texels that may hold a depth below 1 (written
    // by the last drawing; the whole layer when the texture is new, which holds zeros).
    std::vector<TexelRect> dirty_2d_, dirty_cube_;
    std::vector<TexelRect> covers_; // draw()'s, per view
    std::vector<View> views_;
    ShadowBlock pending_{}; // prepare()'s block, written by draw()
};

} // namespace orrery::render::detail
