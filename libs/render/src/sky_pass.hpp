#pragma once
// The sky pass of Renderer (set_sky(), ViewOptions::sky): a cube map or an equirectangular sRGB
// texture drawn on the far plane behind the meshes.

#include <span>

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
    void draw(const Camera& camera, int width, int height) const;

private:
    Program cube_, equirect_;
    GlVertexArray vertex_array_;
    GlTexture texture_;
    bool is_equirect_ = false;
};

} // namespace orrery::render::detail
