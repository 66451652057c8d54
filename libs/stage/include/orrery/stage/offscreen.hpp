#pragma once
// A Stage drawing into an 8-bit offscreen target that can be read back: pictures for
// `engine --headless`, the golden-image tests and the benchmarks. What it draws is what the
// window shows with the menu hidden.

#include <orrery/geometry/result.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/image.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/stage.hpp>

namespace orrery::stage {

class OffscreenRenderer {
public:
    /// A Stage for `scene` and a width x height RGBA8 target. Keeps `scene` by reference. Needs a
    /// current GL 4.5 context. Precondition: width, height >= 1.
    [[nodiscard]] static Result<OffscreenRenderer>
    create(const LoadedScene& scene, int width, int height, const StageOptions& options = {});

    /// Draws one frame into the target (no readback; the GL work may still be queued).
    [[nodiscard]] Status draw(const FrameRequest& request);
    /// Reads the last drawn frame back, top row first (waits for the GL).
    [[nodiscard]] render::Image read() const;

    [[nodiscard]] Stage& stage() noexcept { return stage_; }
    [[nodiscard]] const Stage& stage() const noexcept { return stage_; }

private:
    OffscreenRenderer(Stage stage, render::RenderTarget display);
    Stage stage_;
    render::RenderTarget display_;
};

/// OffscreenRenderer::create(), draw(request), read() in one call.
[[nodiscard]] Result<render::Image>
render_offscreen(const LoadedScene& scene, const FrameRequest& request, int width, int height);

} // namespace orrery::stage
