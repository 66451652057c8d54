#pragma once
// Reading one pixel of a scene target back: the object id the mesh pass wrote (an R32Ui colour
// attachment, see Renderer::render()) and the depth there. Picking in a window must not stall the
// frame, so PixelProbe copies the pixel into a pixel-buffer object and hands the values over once
// a fence says the GPU is done (a frame or so later); read_pixel_sample() is the waiting version
// for the command line and the tests.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include <orrery/render/framebuffer.hpp>
#include <orrery/render/gl_object.hpp>

namespace orrery::render {

/// The object id written by Renderer::render() where no mesh is.
inline constexpr std::uint32_t no_object = 0;

/// One pixel of a scene target.
struct PixelSample {
    std::uint32_t object = no_object; ///< the DrawItem::id drawn there; no_object for background
    float depth = 1.0f;               ///< window-space depth in [0, 1] (1 = far plane / cleared)
};

/// Reads pixel (x, y) (column from the left, row from the TOP, as in images) of colour attachment
/// `id_attachment` and of the depth buffer of `target`; waits for the GL. Precondition: the
/// attachment is ColorFormat::R32Ui, the target has depth, (x, y) lies inside it.
[[nodiscard]] PixelSample read_pixel_sample(const RenderTarget& target, std::size_t id_attachment,
                                            int x, int y);

/// An asynchronous read of one pixel sample through a pixel-buffer object and a fence.
/// Move-only; needs a current GL context for its whole life.
class PixelProbe {
public:
    PixelProbe() = default;
    [[nodiscard]] static PixelProbe create(std::string_view label = "pixel probe");
    PixelProbe(PixelProbe&&) noexcept;
    PixelProbe& operator=(PixelProbe&&) noexcept;
    PixelProbe(const PixelProbe&) = delete;
    PixelProbe& operator=(const PixelProbe&) = delete;
    ~PixelProbe();

    /// Queues the copy of pixel (x, y) (row from the top) of `target` into the buffer, replacing a
    /// request still pending. Returns at once. Preconditions as read_pixel_sample().
    void request(const RenderTarget& target, std::size_t id_attachment, int x, int y);
    /// Whether a request is waiting for its values.
    [[nodiscard]] bool pending() const noexcept { return fence_ != nullptr; }
    /// The requested sample once the GPU has written it (never waits); empty while it has not or
    /// when nothing is pending. A sample is returned once.
    [[nodiscard]] std::optional<PixelSample> poll();
    /// Forgets a pending request.
    void cancel() noexcept;

private:
    GlBuffer buffer_;
    void* fence_ = nullptr; // GLsync
};

} // namespace orrery::render
