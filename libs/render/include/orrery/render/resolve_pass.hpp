#pragma once
// The last step of a frame: turning the renderer's linear HDR target into display pixels. The
// renderer never calls it; the application runs Renderer::render() and then a ResolvePass, so
// the step can be swapped: SrgbResolve (<orrery/render/srgb_resolve.hpp>) clamps and encodes,
// postfx::Pipeline adds bloom, tone mapping and gamma.

#include <orrery/geometry/result.hpp>
#include <orrery/render/framebuffer.hpp>

namespace orrery::render {

class ResolvePass {
public:
    ResolvePass() = default;
    ResolvePass(const ResolvePass&) = delete;
    ResolvePass& operator=(const ResolvePass&) = delete;
    virtual ~ResolvePass() = default;

    /// Reads `scene` (the HDR target the renderer drew, colour attachment 0) and writes
    /// display-referred colour into framebuffer `destination` (0 = the default framebuffer) over
    /// a width x height viewport. Leaves depth test, blending and culling disabled.
    [[nodiscard]] virtual Status resolve(const RenderTarget& scene, unsigned destination, int width,
                                         int height) = 0;

protected:
    ResolvePass(ResolvePass&&) noexcept = default;
    ResolvePass& operator=(ResolvePass&&) noexcept = default;
};

} // namespace orrery::render
