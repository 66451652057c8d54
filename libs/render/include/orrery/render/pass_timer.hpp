#pragma once
// GPU time of each pass of a frame, from GL timer queries (GL_TIME_ELAPSED, core since GL 3.3).
// The frame's owner brackets each pass with begin()/end() (passes do not nest); results are read
// a few frames later without stalling (latest()), or right away after a readback (wait_frame()).
// Under llvmpipe a query measures only the time its rasteriser threads spent between the two
// marks, and llvmpipe defers and overlaps work across passes (a shadow map is drawn when a later
// pass samples it), so its per-pass figures can be far off: PassClock::Wall measures each pass by
// the wall clock between two glFinish() calls instead (exact, and it slows the frame a little).

#include <array>
#include <chrono>
#include <cstddef>
#include <string_view>
#include <vector>

#include <orrery/render/gl_object.hpp>

namespace orrery::render {

/// The passes of a frame, in drawing order: the shadow maps, the scene, post-processing, the menu.
enum class Pass { Shadow, Scene, Bright, Bloom, Composite, Menu };
inline constexpr std::size_t pass_count = 6;

/// How PassTimer measures a pass.
enum class PassClock {
    Gpu,  ///< GL timer queries (GL_TIME_ELAPSED), read without stalling the GL
    Wall, ///< the wall clock between glFinish() before and after the pass
};

/// "shadow", "scene", "bright", "bloom", "composite", "menu".
[[nodiscard]] std::string_view to_string(Pass pass) noexcept;

/// Milliseconds per pass (indexed by Pass); a pass the frame did not run is < 0.
struct PassTimes {
    std::array<double, pass_count> ms{-1.0, -1.0, -1.0, -1.0, -1.0, -1.0};
    [[nodiscard]] double operator[](Pass pass) const noexcept {
        return ms[static_cast<std::size_t>(pass)];
    }
};

class PassTimer {
public:
    /// A timer that records nothing (begin() and end() do nothing; latest() stays empty).
    PassTimer() = default;
    /// `frames` sets of queries in flight (>= 1), measuring by `clock`, one frame in `every`
    /// (>= 1; the others run untimed: a timer query costs llvmpipe about 3 % of the demo's
    /// frame, so a display that only shows the times measures every few frames). Needs a
    /// current GL context.
    [[nodiscard]] static PassTimer create(int frames = 3, PassClock clock = PassClock::Gpu,
                                          int every = 1);

    [[nodiscard]] bool enabled() const noexcept { return !frames_.empty(); }
    /// Starts a frame: when it is one to time, reads the results of every timed frame at least
    /// `frames` frames back (latest() then holds the newest of them; waiting only if the GL has
    /// not finished those yet) and reuses the oldest set of queries.
    void begin_frame();
    /// Whether the frame begun last is timed (begin() and end() measure it).
    [[nodiscard]] bool timing() const noexcept { return enabled() && started_ && timing_; }
    void begin(Pass pass);
    void end(Pass pass);
    /// The times of the newest frame whose results have been read.
    [[nodiscard]] const PassTimes& latest() const noexcept { return latest_; }
    /// Waits for the frame begun last and returns its times (use after a readback, when the GL
    /// has finished anyway); latest() when that frame was not timed.
    [[nodiscard]] const PassTimes& wait_frame();

private:
    struct Frame {
        std::array<GlQuery, pass_count> queries;
        std::array<bool, pass_count> used{};
        std::array<double, pass_count> wall_ms{}; // PassClock::Wall
        bool pending = false;
        long long frame = 0; // the frame (begin_frame() count) it timed
    };
    void collect(Frame& frame);
    std::vector<Frame> frames_;
    std::size_t current_ = 0;
    bool started_ = false;
    bool timing_ = false;  // the frame begun last is timed
    int every_ = 1;        // create()'s
    long long frame_ = -1; // frames begun

    PassTimes latest_;
    PassClock clock_ = PassClock::Gpu;
    std::chrono::steady_clock::time_point wall_start_;
};

} // namespace orrery::render
