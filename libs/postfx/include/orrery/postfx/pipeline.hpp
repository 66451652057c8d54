#pragma once
// The post-processing pipeline: a render::ResolvePass that turns the renderer's HDR target into
// display pixels with bloom and one composite pass (scene + strength * bloom, tone curve, gamma).
// It owns no scene target: it reads whatever RGBA16F target it is given.
//
//   auto pipeline = postfx::Pipeline::create().value();
//   renderer.render(frame, view, hdr);        // hdr: the application's RGBA16F RenderTarget
//   pipeline.apply(settings, hdr, 0);         // 0 = the default framebuffer
//
// Passes (docs/postfx.md):
//   PingPong: bright pass (full size) -> blur_passes separable Gaussian passes -> composite.
//   Chain:    bright pass (full size) -> 13-tap downsamples to half, quarter, ... size (Karis
//             average on the first) -> 3x3 tent upsamples added level by level -> composite,
//             which samples the half-size sum bilinearly and divides it by the level count.
// Non-finite HDR values (NaN, +-Inf) count as black and negative values as 0 everywhere, so one
// broken pixel never spreads.

#include <memory>

#include <orrery/geometry/result.hpp>
#include <orrery/postfx/settings.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/pass_timer.hpp>
#include <orrery/render/resolve_pass.hpp>

namespace orrery::postfx {

namespace detail {
struct PipelineAccess;
}

/// Requires a current GL 4.5 core context for its whole life. Move-only.
class Pipeline final : public render::ResolvePass {
public:
    /// Compiles the shaders of the default Settings (the chain bloom and the composites); those
    /// of other settings (ping-pong) are compiled by the first resolve() that needs them. Fails
    /// (create() or that resolve()) with a file:line message when one does not compile. The bloom
    /// targets are made at the first resolve, for the size of the scene target it reads, and made
    /// again when that size changes.
    [[nodiscard]] static Result<Pipeline> create();
    Pipeline(Pipeline&&) noexcept;
    Pipeline& operator=(Pipeline&&) noexcept;
    ~Pipeline() override;

    /// The settings resolve() applies (default Settings{}). Precondition: validate(settings) is
    /// ok (throws PreconditionError with its message).
    void set_settings(const Settings& settings);
    [[nodiscard]] const Settings& settings() const noexcept;

    /// Times the bright pass, the bloom and the composite of each resolve() with `timer`
    /// (Pass::Bright, Bloom, Composite); nullptr (the default) times nothing. The timer must
    /// outlive the pipeline or be unset first.
    void set_pass_timer(render::PassTimer* timer) noexcept;

    /// Bloom + composite from `scene` (colour attachment 0, RGBA16F) into framebuffer
    /// `destination` (0 = default) with settings(). Leaves blending, depth test and culling
    /// disabled. Precondition: width x height is the size of `scene`.
    [[nodiscard]] Status resolve(const render::RenderTarget& scene, unsigned destination, int width,
                                 int height) override;
    /// set_settings(settings), then resolve() at the scene's size.
    [[nodiscard]] Status apply(const Settings& settings, const render::RenderTarget& scene,
                               unsigned destination);

    struct Impl;

private:
    friend struct detail::PipelineAccess;
    explicit Pipeline(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Chain levels actually used for `requested` at a width x height scene: at most requested, and
/// only while a level is at least 1 pixel in both directions (level 0 is ceil(w / 4) x
/// ceil(h / 4), each next level half the previous one: 1 + floor(log2(min(ceil(w / 4), ceil(h /
/// 4))))).
[[nodiscard]] int chain_levels(int width, int height, int requested) noexcept;

} // namespace orrery::postfx
