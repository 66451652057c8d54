#pragma once
// Sequences of frames: the output file pattern (`out_%04d.png`), where the frames go (a
// FrameSink), and the loop that renders frames first..first+count-1 of an animation into a sink.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <orrery/geometry/result.hpp>
#include <orrery/render/image.hpp>
#include <orrery/stage/offscreen.hpp>
#include <orrery/stage/stage.hpp>

namespace orrery::stage {

/// Most frames one sequence may have.
inline constexpr long long max_sequence_frames = 1'000'000;
/// Widest field a pattern's conversion may ask for (`%012d`).
inline constexpr int max_pattern_width = 12;

/// An output path pattern. A single picture takes the path literally; a sequence needs exactly
/// one integer conversion, `%d` or `%0Nd` (N <= max_pattern_width), and reads `%%` as a literal
/// percent sign. The frame index is the frame's number in the whole animation (from 0).
class FramePattern {
public:
    /// Checks `pattern`; the Error (file empty, line 0) says what is wrong.
    [[nodiscard]] static Result<FramePattern> parse(std::string_view pattern, bool sequence);
    /// The file of frame `index` (>= 0).
    [[nodiscard]] std::filesystem::path path(long long index) const;
    [[nodiscard]] bool sequence() const noexcept { return sequence_; }
    /// Every folder that frames first..first+count-1 go to exists and takes new files (one is
    /// created and removed in each), and no frame file (the first of each folder) exists as
    /// anything but a regular file: else an Error naming the first frame file at fault, and why.
    /// Checked before anything is rendered.
    [[nodiscard]] Status check_folders(long long first, long long count) const;

private:
    std::string prefix_, suffix_; // around the conversion (with %% already unescaped)
    int width_ = 0;               // zero-padded width, 0 = none
    bool sequence_ = false;
};

/// Where rendered frames go, in order.
class FrameSink {
public:
    virtual ~FrameSink() = default;
    /// Takes frame `index` (its number in the whole animation).
    [[nodiscard]] virtual Status write(long long index, const render::Image& image) = 0;
    /// After the last frame: flushes what is still buffered.
    [[nodiscard]] virtual Status finish() { return Ok{}; }
};

/// Each frame as its own PNG file, written atomically (write_png()). The encoding and writing run
/// on a worker thread while the next frame renders: write() copies the frame into a queue of at
/// most `queue_frames` frames (waiting while it is full) and returns. A failed write is returned
/// by the next write() or by finish(), which waits for every queued frame; after a failure no
/// further frame is written.
class PngSequence final : public FrameSink {
public:
    explicit PngSequence(FramePattern pattern, int queue_frames = 2);
    PngSequence(const PngSequence&) = delete;
    PngSequence& operator=(const PngSequence&) = delete;
    /// Waits for the frames still queued (as finish(), dropping its result).
    ~PngSequence() override;
    [[nodiscard]] Status write(long long index, const render::Image& image) override;
    [[nodiscard]] Status finish() override;

private:
    struct Queue;
    FramePattern pattern_;
    std::unique_ptr<Queue> queue_;
};

struct Sequence {
    /// What every frame draws; its time is replaced by start_time + index / fps.
    FrameRequest frame;
    double start_time = 0.0; ///< the time of frame 0, seconds
    double fps = 25.0;       ///< > 0
    long long first = 0;     ///< the first frame to render, >= 0
    long long count = 1;     ///< how many, in [1, max_sequence_frames]
    /// Called after each frame with (frames done, count).
    std::function<void(long long, long long)> progress;
    /// Called after each frame has been drawn, read back and handed to the sink, with the frame's
    /// index and time (the renderer's stats and pass timer describe that frame then).
    std::function<void(long long, double)> after_frame;
};

/// Renders frames first..first+count-1 into `sink`, then finishes it. Stops at the first error.
[[nodiscard]] Status render_sequence(OffscreenRenderer& renderer, const Sequence& sequence,
                                     FrameSink& sink);

} // namespace orrery::stage
