#pragma once
// The sky pass of Renderer (set_sky(), ViewOptions::sky): a cube map or an equirectangular sRGB
// texture drawn on the far plane behind the meshes.

#include <span>

#include <glm/mat4x4.hpp>

#include <orrery/geometry/result.hpp>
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
    /// Draws the sky into the bound framebuffer (a width x height viewport) where the depth is
    /// still 1; leaves depth writes on and the depth test GL_LESS, as the renderer expects.
    /// When the camera's rotation and projection and the size are those of the frame before, the
    /// sky's picture is drawn once into a cache (RGBA32F, width x height) and copied from there
    /// while they stay: the same pixels, a texel fetch instead of the projection and the lookup.
    /// Returns whether the picture came from the cache.
    bool draw(const Camera& camera, int width, int height);

private:
    void draw_sky(const glm::mat4& inverse_rotation_projection, int width, int height) const;

    Program cube_, equirect_, cached_;
    GlTexture cache_;
    GlFramebuffer cache_framebuffer_;
    int cache_width_ = 0, cache_height_ = 0;
    bool cache_valid_ = false;
    glm::mat4 cache_key_{0.0f}, last_key_{0.0f}; // inverse(projection * rotation)
    int last_width_ = 0, last_height_ = 0;
    GlVertexArray vertex_array_;
    GlTexture texture_;
    bool is_equirect_ = false;
};

} // namespace orrery::render::detail
