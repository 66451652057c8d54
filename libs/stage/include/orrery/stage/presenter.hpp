#pragma once
// The HDR target a frame is drawn into, and the step that turns it into display pixels: the
// postfx pipeline (bloom, tone curve, gamma) or the renderer's plain sRGB resolve. There is one
// HDR target per Presenter, and nothing else in the library stack allocates one.

#include <optional>

#include <orrery/geometry/result.hpp>
#include <orrery/postfx/pipeline.hpp>
#include <orrery/postfx/settings.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/pass_timer.hpp>
#include <orrery/render/srgb_resolve.hpp>

namespace orrery::stage {

class Presenter {
public:
    /// Compiles the postfx pipeline (the plain sRGB resolve at its first use) and creates the
    /// width x height target: RGBA16F colour, the object ids as attachment 1 (R32Ui, for
    /// picking) and depth.
    /// Needs a current GL 4.5 context. Precondition: width, height >= 1.
    [[nodiscard]] static Result<Presenter> create(int width, int height);

    /// A new target for a new size (no-op when unchanged). Precondition: width, height >= 1.
    [[nodiscard]] Status resize(int width, int height);
    [[nodiscard]] const render::RenderTarget& hdr_target() const noexcept { return hdr_; }
    /// The colour attachment of hdr_target() holding the object ids.
    static constexpr std::size_t id_attachment = 1;
    [[nodiscard]] int width() const noexcept { return hdr_.width(); }
    [[nodiscard]] int height() const noexcept { return hdr_.height(); }

    /// Writes hdr_target() as display colour into framebuffer `destination` (0 = the default
    /// framebuffer, which must be width() x height()): through postfx with `post`, or the plain
    /// sRGB resolve when `post` is empty. Precondition: postfx::validate(*post) is ok.
    [[nodiscard]] Status present(const std::optional<postfx::Settings>& post, unsigned destination);

    /// Times the passes of present() with `timer` (nullptr: none): postfx's bright, bloom and
    /// composite, or the plain resolve as the composite. `timer` must outlive the presenter.
    void set_pass_timer(render::PassTimer* timer) noexcept;

    /// Writes hdr_target() clamped to [0, 1] into `destination` with no encoding, tone curve or
    /// bloom: the course look, whose target already holds display colour (render::Look::Course).
    [[nodiscard]] Status present_display(unsigned destination);

private:
    explicit Presenter(postfx::Pipeline pipeline);
    render::RenderTarget hdr_;
    std::optional<render::SrgbResolve> srgb_; // made by the first present() without post
    std::optional<render::SrgbResolve> copy_; // gamma 1, a clamped copy: made by the first
                                              // present_display()
    postfx::Pipeline pipeline_;
    render::PassTimer* timer_ = nullptr;
};

} // namespace orrery::stage
