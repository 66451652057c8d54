#pragma once
// Not API: single passes of the pipeline, one at a time, for the benchmarks that measure what each
// costs (benchmarks/postfx). Each is one full-screen draw at the scene's size, or the half size
// for the chain's first level.

#include <orrery/postfx/pipeline.hpp>
#include <orrery/postfx/settings.hpp>
#include <orrery/render/framebuffer.hpp>

namespace orrery::postfx::detail {

enum class Pass {
    Copy,           ///< texelFetch copy of the scene: the floor for any full-screen pass
    CopyWithBright, ///< the copy also writing the report's bright colour to a 2nd attachment
    BrightPass,     ///< the ping-pong bright pass (threshold, knee, scrub)
    Blur9,          ///< one horizontal Gaussian pass with 9 fetches
    Blur5,          ///< the same with 5 bilinear fetches
    /// The chain's first level: the bright pass per pixel fused with a 2x2 Karis average, at
    /// half size (prefilter.frag).
    FirstDownsample,
};

/// Runs one pass with `settings`, reading `scene` (colour attachment 0, RGBA16F).
void run_pass(Pipeline& pipeline, Pass pass, const Settings& settings,
              const render::RenderTarget& scene);

struct PipelineAccess {
    static Pipeline::Impl* impl(Pipeline& pipeline) { return pipeline.impl_.get(); }
};

} // namespace orrery::postfx::detail
