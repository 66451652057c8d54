#pragma once
// Frames to a video file through the `ffmpeg` program (Debian's ffmpeg package), as a FrameSink:
// raw RGBA frames go down a pipe to ffmpeg, which encodes H.264 in yuv420p with the index in
// front (+faststart, so the video plays while it downloads). The file appears whole or not at
// all: ffmpeg writes a temporary file in the output's folder, renamed over the output by
// finish() once ffmpeg exited with status 0; on any failure (and when the sink is destroyed
// unfinished) ffmpeg is stopped and the temporary removed.

#include <filesystem>
#include <memory>
#include <string>

#include <orrery/geometry/result.hpp>
#include <orrery/stage/sequence.hpp>

namespace orrery::stage {

/// The ffmpeg program on PATH; else an Error (no file, line 0) saying to install the `ffmpeg`
/// package. Called before anything is rendered.
[[nodiscard]] Result<std::filesystem::path> find_ffmpeg();

/// Whether `path` names a video Mp4Sink writes (its extension is .mp4, any case).
[[nodiscard]] bool is_video_path(const std::filesystem::path& path);

struct VideoOptions {
    int width = 0;     ///< frame width, even, >= 2
    int height = 0;    ///< frame height, even, >= 2
    double fps = 25.0; ///< frames per second, > 0
    /// x264's constant rate factor: 0 lossless .. 51; 17 is about visually lossless.
    int crf = 17;
};

/// A video being written by an ffmpeg process.
class Mp4Sink final : public FrameSink {
public:
    /// Starts `ffmpeg` encoding into a temporary file beside `output`. Fails (naming `output`)
    /// on an odd or zero size (yuv420p halves both), a missing folder, or ffmpeg not starting.
    [[nodiscard]] static Result<Mp4Sink> open(const std::filesystem::path& ffmpeg,
                                              const std::filesystem::path& output,
                                              const VideoOptions& options);
    Mp4Sink(Mp4Sink&&) noexcept;
    Mp4Sink& operator=(Mp4Sink&&) noexcept;
    /// Unfinished: stops ffmpeg and removes the temporary file.
    ~Mp4Sink() override;

    /// Sends one frame (its size must be the video's); the index only orders messages.
    [[nodiscard]] Status write(long long index, const render::Image& image) override;
    /// Closes the pipe, waits for ffmpeg and renames the file into place; the Error carries
    /// ffmpeg's own message when it failed.
    [[nodiscard]] Status finish() override;

private:
    struct Impl;
    explicit Mp4Sink(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace orrery::stage
