#include <orrery/stage/presenter.hpp>

#include <fmt/format.h>

namespace orrery::stage {

Presenter::Presenter(postfx::Pipeline pipeline) : pipeline_(std::move(pipeline)) {}

Result<Presenter> Presenter::create(int width, int height) {
    auto pipeline = postfx::Pipeline::create();
    if (!pipeline) {
        return pipeline.error();
    }
    Presenter presenter(std::move(*pipeline));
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
    auto hdr = render::RenderTarget::create(
        {.width = width,
         .height = height,
         .colors = {render::ColorFormat::Rgba16F, render::ColorFormat::R32Ui},
         .depth = true,
         .label = "scene HDR colour"});
    if (!hdr) {
        return hdr.error();
    }
    hdr_ = std::move(*hdr);
    return Ok{};
}

Status Presenter::present(const std::optional<postfx::Settings>& post, unsigned destination) {
    if (post) {
        pipeline_.set_settings(*post);
        return pipeline_.resolve(hdr_, destination, hdr_.width(), hdr_.height());
    }
    if (!srgb_) {
        auto srgb = render::SrgbResolve::create();
        if (!srgb) {
            return srgb.error();
        }
        srgb_ = std::move(*srgb);
    }
    if (timer_ != nullptr) {
        timer_->begin(render::Pass::Composite);
    }
    Status resolved = srgb_->resolve(hdr_, destination, hdr_.width(), hdr_.height());
    if (timer_ != nullptr) {
        timer_->end(render::Pass::Composite);
    }
    return resolved;
}

void Presenter::set_pass_timer(render::PassTimer* timer) noexcept {
    timer_ = timer;
    pipeline_.set_pass_timer(timer);
}

Status Presenter::present_display(unsigned destination) {
    if (!copy_) {
        auto copy = render::SrgbResolve::create(1.0f);
        if (!copy) {
            return copy.error();
        }
        copy_ = std::move(*copy);
    }
    if (timer_ != nullptr) {
        timer_->begin(render::Pass::Composite);
    }
    Status resolved = copy_->resolve(hdr_, destination, hdr_.width(), hdr_.height());
    if (timer_ != nullptr) {
        timer_->end(render::Pass::Composite);
    }
    return resolved;
}

} // namespace orrery::stage
