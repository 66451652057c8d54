#pragma once
// The plain resolve pass: the HDR target clamped to [0, 1] and encoded for display, no tone
// mapping. What `engine --no-postfx` and the render tests show.

#include <memory>

#include <orrery/geometry/result.hpp>
#include <orrery/render/resolve_pass.hpp>

namespace orrery::render {

/// Clamp to [0, 1], then encode with the exact sRGB curve (gamma <= 0, the default) or a power
/// 1/gamma. The sizes of scene and destination must match.
class SrgbResolve final : public ResolvePass {
public:
    /// Compiles its shader. Needs a current GL 4.5 context.
    [[nodiscard]] static Result<SrgbResolve> create(float gamma = 0.0f);
    SrgbResolve(SrgbResolve&&) noexcept;
    SrgbResolve& operator=(SrgbResolve&&) noexcept;
    ~SrgbResolve() override;

    /// Precondition: width x height is the size of `scene`.
    [[nodiscard]] Status resolve(const RenderTarget& scene, unsigned destination, int width,
                                 int height) override;

private:
    struct Impl;
    explicit SrgbResolve(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace orrery::render
