#pragma once
// The post-processing pipeline: an HDR RGBA16F target the renderer draws into, then bloom and one
// composite pass (scene + strength * bloom, tone curve, gamma) into any framebuffer.
//
//   auto pipeline = postfx::Pipeline::create(width, height).value();
//   renderer.render(frame, view, pipeline.hdr_target());
//   pipeline.apply(settings, 0);            // 0 = the default framebuffer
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

namespace orrery::postfx {

/// Single passes, exposed for benchmarks (each one full-screen draw at the HDR size, or the half
/// size for the chain's first downsample).
enum class Pass {
    Copy,            ///< texelFetch copy of the HDR target: the floor for any full-screen pass
    CopyWithBright,  ///< the copy also writing the report's bright colour to a 2nd attachment
    BrightPass,      ///< the ping-pong bright pass (threshold, knee, scrub)
    Blur9,           ///< one horizontal Gaussian pass with 9 fetches
    Blur5,           ///< the same with 5 bilinear fetches
    FirstDownsample, ///< the chain's first level: 13 taps of the bright pass, Karis average
    /// The alternative not taken: the first downsample reading the HDR target and applying
    /// scrub + threshold to each bilinear tap (no full-size bright pass; docs/postfx.md).
    FirstDownsamplePrefilter,
};

/// Owns the HDR target and the bloom targets. Requires a current GL 4.5 core context for its
/// whole life. Move-only.
class Pipeline {
public:
    /// Compiles the shaders and creates a width x height HDR target (RGBA16F colour, 24-bit
    /// depth). Fails with a file:line message when a shader does not compile.
    /// Precondition: width, height >= 1.
    [[nodiscard]] static Result<Pipeline> create(int width, int height);
    Pipeline(Pipeline&&) noexcept;
    Pipeline& operator=(Pipeline&&) noexcept;
    ~Pipeline();

    /// Recreates the targets for a new size (no-op when unchanged). The HDR content is lost.
    /// Precondition: width, height >= 1.
    [[nodiscard]] Status resize(int width, int height);
    [[nodiscard]] int width() const noexcept;
    [[nodiscard]] int height() const noexcept;

    /// The target the renderer draws linear HDR colour into (colour attachment 0, RGBA16F).
    [[nodiscard]] const render::RenderTarget& hdr_target() const noexcept;

    /// Bloom + composite from hdr_target() into framebuffer `destination` (0 = default) over a
    /// width() x height() viewport. Leaves blending, depth test and culling disabled.
    /// Precondition: validate(settings) is ok (throws PreconditionError with its message).
    [[nodiscard]] Status apply(const Settings& settings, unsigned destination);
    /// The same reading `scene` (colour attachment 0, the size of this pipeline) instead.
    [[nodiscard]] Status apply(const Settings& settings, const render::RenderTarget& scene,
                               unsigned destination);

    /// Chain levels actually used for `requested` at the current size: at most requested, and
    /// only while a level is at least 1 pixel in both directions (floor(log2(min(w, h)))).
    [[nodiscard]] int chain_levels(int requested) const noexcept;

    /// Runs one pass (see Pass) with `settings` reading hdr_target(), for benchmarks.
    void run_pass(Pass pass, const Settings& settings);

private:
    struct Impl;
    explicit Pipeline(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace orrery::postfx
