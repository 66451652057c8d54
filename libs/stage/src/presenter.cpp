#include <orrery/stage/presenter.hpp>

#include <fmt/format.h>

namespace orrery::stage {

Presenter::Presenter(render::SrgbResolve srgb, render::SrgbResolve copy, postfx::Pipeline pipeline)
    : srgb_(std::move(srgb)), copy_(std::move(copy)), pipeline_(std::move(pipeline)) {}

Result<Presenter> Presenter::create(int width, int height) {
    auto srgb = render::SrgbResolve::create();
    if (!srgb) {
        return srgb.error();
    }
    auto copy = render::SrgbResolve::create(1.0f);
    if (!copy) {
        return copy.error();
    }
    auto pipeline = postfx::Pipeline::create();
    if (!pipeline) {
        return pipeline.error();
    }
    Presenter presenter(std::move(*srgb), std::move(*copy), std::move(*pipeline));
    if (auto sized = presenter.resize(width, height); !sized) {
        return sized.error();
    }
    return presenter;
}

Status Presenter::resize(int width, int height) {
    if (width < 1 || height < 1) {
        throw PreconditionError(fmt::format(
            "stage::Presenter::resize(): expected a size >= 1x1, got {}x{}", width, height));
    }
    if (hdr_.width() == width && hdr_.height() == height) {
        return Ok{};
    }
    auto hdr = render::RenderTarget::create({.width = width,
                                             .height = height,
                                             .colors = {render::ColorFormat::Rgba16F},
                                             .depth = true,
                                             .label = "scene HDR colour"});
    if (!hdr) {
        return hdr.error();
    }
    hdr_ = std::move(*hdr);
    return Ok{};
}

Status Presenter::present(const std::optional<postfx::Settings>& post, unsigned destination) {
    render::ResolvePass* pass = &srgb_;
    if (post) {
        pipeline_.set_settings(*post);
        pass = &pipeline_;
    }
    return pass->resolve(hdr_, destination, hdr_.width(), hdr_.height());
}

Status Presenter::present_display(unsigned destination) {
    return copy_.resolve(hdr_, destination, hdr_.width(), hdr_.height());
}

} // namespace orrery::stage
