#pragma once
// The sky pass of Renderer (set_sky(), ViewOptions::sky): a cube map or an equirectangular sRGB
// texture drawn on the far plane behind the meshes.

#include <span>

#include <glm/mat4x4.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/gl_object.hpp>
#include <orrery/render/image.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/render/shader.hpp>

namespace orrery::render::detail {

class SkyPass {
public:
    SkyPass() = default;
    /// Compiles the two variants (cube, equirectangular).
    [[nodiscard]] static Result<SkyPass> create();
    /// As Renderer::set_sky().
    void set_images(std::span<const Image> images);
    [[nodiscard]] bool has_sky() const noexcept { return static_cast<bool>(texture_); }
    /// Before the frame's target is bound: when the camera's rotation and projection and the
    /// target's size are those of the frame before, makes sure the sky's picture is in a cache of
    /// the target's colour format and size (drawing it there once; this binds the cache's
    /// framebuffer) and returns true: copy_into() then fills the target's colour attachment 0
    /// with it, the meshes draw over it and the target's clear may skip that attachment. The copy
    /// (glCopyImageSubData) is a memory copy, not a pass, of the values the sky shader would
    /// write into the target, bit for bit. Otherwise (a turning camera, a first frame, no sky)
    /// returns false: draw_behind() draws the sky after the opaque meshes. Called once a frame
    /// while the view has a sky.
    bool prepare(const Camera& camera, const RenderTarget& target);
    /// Copies the cached picture into colour attachment 0 of `target` (after prepare() said so).
    void copy_into(const RenderTarget& target) const;
    /// Draws the sky into the bound framebuffer (a width x height viewport) where the depth is
    /// still 1, with the view prepare() was last given; leaves depth writes on and the depth test
    /// GL_LESS, as the renderer expects.
    void draw_behind(int width, int height) const;

private:
    void draw_sky(const glm::mat4& inverse_rotation_projection, int width, int height) const;

    Program cube_, equirect_;
    RenderTarget cache_; // the sky alone, in the target's colour format
    bool cache_valid_ = false;
    glm::mat4 cache_key_{0.0f}, last_key_{0.0f}; // inverse(projection * rotation)
    int last_width_ = 0, last_height_ = 0;
    GlVertexArray vertex_array_;
    GlTexture texture_;
    bool is_equirect_ = false;
};

} // namespace orrery::render::detail
