#include <orrery/stage/offscreen.hpp>

namespace orrery::stage {

OffscreenRenderer::OffscreenRenderer(Stage stage, render::RenderTarget display)
    : stage_(std::move(stage)), display_(std::move(display)) {}

Result<OffscreenRenderer> OffscreenRenderer::create(const LoadedScene& scene, int width, int height,
                                                    const StageOptions& options) {
    auto stage = Stage::create(scene, width, height, options);
    if (!stage) {
        return stage.error();
    }
    auto display = render::RenderTarget::create({.width = width,
                                                 .height = height,
                                                 // sRGB storage: the resolve passes' sRGB
                                                 // curve is the GL's, as it writes.
                                                 .colors = {render::ColorFormat::Srgb8Alpha8},
                                                 .depth = false,
                                                 .label = "offscreen display colour"});
    if (!display) {
        return display.error();
    }
    return OffscreenRenderer(std::move(*stage), std::move(*display));
}

Status OffscreenRenderer::draw(const FrameRequest& request) {
    return stage_.draw(request, display_.framebuffer());
}

render::Image OffscreenRenderer::read() const {
    return display_.read_rgba8();
}

Result<render::Image> render_offscreen(const LoadedScene& scene, const FrameRequest& request,
                                       int width, int height) {
    auto renderer = OffscreenRenderer::create(scene, width, height);
    if (!renderer) {
        return renderer.error();
    }
    if (auto drawn = renderer->draw(request); !drawn) {
        return drawn.error();
    }
    return renderer->read();
}

} // namespace orrery::stage
