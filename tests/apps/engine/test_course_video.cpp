// test_3_1 against the course's video of it (phase3/test_3_1.mp4): the animation, not one frame.
//
// The video is a screen recording (960x540, 30 frames/s, 6.3 s = 189 frames) of the course's
// engine in a maximised window: a taskbar on the left, a title bar on top, and the client area
// found here by stage::find_client_area() on the first frame (docs/CONFORMANCE.md gives it). The
// scene clock of the recording started ORRERY_VIDEO_OFFSET seconds before the video's first
// frame (found once by the search case below, and documented). Every 8th frame (24 frames, the
// whole video: it is 6.3 s long, not the 30 s period of the scene) is compared with
// `engine --headless --look course` at the matching time, drawn as the course draws phase 3
// (white wireframe, axes, the curve) at the client area's size: F >= 0.90 for every frame.
// ffmpeg (a test dependency, scripts/deps.txt) decodes only the frames compared. Skips, saying
// why, without the video, ffmpeg, the engine or the staged scenes.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include <orrery/render/image.hpp>
#include <orrery/stage/compare.hpp>
#include <orrery/testing/files.hpp>
#include <orrery/testing/png.hpp>
#include <orrery/testing/run.hpp>

namespace fs = std::filesystem;
namespace stage = orrery::stage;
using orrery::render::Image;
using namespace orrery::testing;

namespace {

const std::string engine = ORRERY_PROGRAM_ENGINE;
const std::string ffmpeg = ORRERY_FFMPEG;
const fs::path staged = ORRERY_STAGED_CONFORMANCE_DIR;
const fs::path video = fs::path(ORRERY_CONFORMANCE_DIR) / "phase3" / "test_3_1.mp4";

constexpr int video_fps = 30;
constexpr int stride = 8;     // every 8th frame: 0, 8, ..., 184
constexpr int compared = 24;  // spread over the whole video (189 frames)
constexpr int client_w = 937; // the maximised window's client area in the video
constexpr int client_h = 534;
// Every compared frame: F >= 0.90 (the bound; measured 0.92-0.995, docs/CONFORMANCE.md).
// The course look orients the teapot by the course's carried align rule (scene::AlignRule::
// CarriedUp); with the fixed-up frame of the modern look, the frames after 25.5 s of scene time
// fell to F 0.69-0.90.
constexpr double min_f = 0.90;

// The recording's own losses, applied to both pictures so that the comparison measures the
// drawing, not the video codec: the screen was recorded at twice the video's size (1-px lines
// show at half intensity: our frames are drawn at 2x and box-filtered down), and H.264's 4:2:0
// chroma smears the thin red and blue axes to grey (so both pictures are compared as their
// luma, Y' = 0.299 R + 0.587 G + 0.114 B, BT.601 as the video's).
Image half(const Image& big) {
    Image out(big.width / 2, big.height / 2);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            int sum[3] = {0, 0, 0};
            for (int dy = 0; dy < 2; ++dy) {
                for (int dx = 0; dx < 2; ++dx) {
                    const Image::Pixel p = big.at(2 * x + dx, 2 * y + dy);
                    sum[0] += p.r;
                    sum[1] += p.g;
                    sum[2] += p.b;
                }
            }
            out.set(x, y,
                    {static_cast<std::uint8_t>((sum[0] + 2) / 4),
                     static_cast<std::uint8_t>((sum[1] + 2) / 4),
                     static_cast<std::uint8_t>((sum[2] + 2) / 4), 255});
        }
    }
    return out;
}

Image luma(const Image& image) {
    Image out(image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const Image::Pixel p = image.at(x, y);
            const auto v =
                static_cast<std::uint8_t>((299 * p.r + 587 * p.g + 114 * p.b + 500) / 1000);
            out.set(x, y, {v, v, v, 255});
        }
    }
    return out;
}

bool available(std::string& why) {
    if (engine.empty()) {
        why = "the engine is not part of this build";
    } else if (ffmpeg.empty()) {
        why = "ffmpeg is not installed (Debian package ffmpeg, scripts/deps.txt)";
    } else if (!fs::is_regular_file(video)) {
        why = "no course video at " + video.string();
    } else if (staged.empty() || !fs::is_regular_file(staged / "phase3" / "bezier_10.3d")) {
        why = "no staged conformance scenes (ORRERY_CONFORMANCE_DIR absent or no generator)";
    } else {
        return true;
    }
    return false;
}

std::string seconds(double t) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(6) << t;
    return out.str();
}

// Video frames first, first + step, ... (count of them) as PNGs video_00.png, video_01.png, ...
std::vector<Image> decode(const fs::path& dir, int first, int step, int count) {
    const std::string select = "select='gte(n\\," + std::to_string(first) + ")*not(mod(n-" +
                               std::to_string(first) + "\\," + std::to_string(step) + "))'";
    const RunResult run =
        run_program({ffmpeg, "-v", "error", "-nostdin", "-y", "-i", video.string(), "-an", "-vf",
                     select, "-vsync", "0", "-frames:v", std::to_string(count), "-start_number",
                     "0", (dir / "video_%02d.png").string()});
    REQUIRE_MESSAGE(run.status == 0, "ffmpeg failed: " << run.err);
    std::vector<Image> frames;
    for (int i = 0; i < count; ++i) {
        std::ostringstream name;
        name << "video_" << std::setw(2) << std::setfill('0') << i << ".png";
        auto image = read_png(dir / name.str());
        REQUIRE_MESSAGE(image.has_value(), "ffmpeg wrote no " << name.str());
        frames.push_back(luma(*image));
    }
    return frames;
}

// Orrery's frames at start, start + step / 30, ... as the course draws phase 3 (count >= 2: a
// sequence, so the output name is a pattern).
std::vector<Image> render(const fs::path& dir, double start, int step, int count,
                          bool load = true) {
    const std::string fps = seconds(static_cast<double>(video_fps) / step);
    const RunResult run = run_program(
        {engine, (staged / "phase3" / "test_3_1.xml").string(), "--headless", "--size",
         std::to_string(2 * client_w) + "x" + std::to_string(2 * client_h), "--look", "course",
         "--wireframe", "--axes", "--curves", "--time", seconds(start), "--fps", fps, "--frames",
         std::to_string(count), "-o", (dir / "ours_%02d.png").string()});
    REQUIRE_MESSAGE(run.status == 0, "engine failed: " << run.err);
    std::vector<Image> frames;
    for (int i = 0; load && i < count; ++i) {
        std::ostringstream name;
        name << "ours_" << std::setw(2) << std::setfill('0') << i << ".png";
        auto image = read_png(dir / name.str());
        REQUIRE_MESSAGE(image.has_value(), "the engine wrote no " << name.str());
        frames.push_back(luma(half(*image)));
    }
    return frames;
}

} // namespace

TEST_CASE("video: test_3_1 follows the course's video frame by frame") {
    std::string why;
    if (!available(why)) {
        MESSAGE("SKIPPED test_3_1.mp4: " << why);
        return;
    }
    const fs::path dir = scratch_dir("video");
    const double offset = ORRERY_VIDEO_OFFSET;
    const std::vector<Image> theirs = decode(dir, 0, stride, compared);
    const std::vector<Image> ours = render(dir, offset, stride, compared);
    // The client area, located once (the window does not move during the recording).
    const auto client = stage::find_client_area(ours[0], theirs[0]);
    if (!client) {
        FAIL(client.error().message);
    }
    MESSAGE("client area at (" << client->x << ", " << client->y << "), " << client_w << "x"
                               << client_h);
    // Right of the taskbar, under the title bar's last row 5 (docs/CONFORMANCE.md); one row of
    // slack for the codec's blur of that edge.
    CHECK(client->x == 23);
    CHECK((client->y == 6 || client->y == 7));
    for (int i = 0; i < compared; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const stage::Comparison c = stage::compare_pictures(ours[k], theirs[k], *client);
        const int frame = i * stride;
        std::ostringstream line;
        line << std::fixed << std::setprecision(3) << "frame " << frame << " (scene time "
             << offset + static_cast<double>(frame) / video_fps << " s): F " << c.f
             << " (precision " << c.precision << ", recall " << c.recall << ")";
        MESSAGE(line.str());
        if (c.f < min_f) {
            (void)write_png(stage::difference_picture(ours[k], theirs[k], *client),
                            dir / ("frame_" + std::to_string(frame) + ".diff.png"));
        }
        CHECK(c.f >= min_f);
    }
}

// Not a check: ORRERY_VIDEO_SEARCH=1 finds the offset between the video and the scene clock
// (how ORRERY_VIDEO_OFFSET was chosen): the video's frames 0, 60, 120 and 180 (0, 2, 4, 6 s)
// against Orrery's at offset + 0, 2, 4, 6 s for every offset in [0, 30) s (one period: the 3 s
// rotation and the 10 s lap) in steps of ORRERY_SEARCH_STEP (default 0.1 s; 2 s must be a whole
// number of steps), printing the mean F of the four. One engine run renders every time needed.
TEST_CASE("video: offset search (ORRERY_VIDEO_SEARCH=1)") {
    std::string why;
    const char* search = std::getenv("ORRERY_VIDEO_SEARCH");
    if (search == nullptr || std::string(search) != "1" || !available(why)) {
        return;
    }
    const char* step_text = std::getenv("ORRERY_SEARCH_STEP");
    const double step = step_text ? std::atof(step_text) : 0.1;
    const int per_2s = static_cast<int>(std::lround(2.0 / step));
    const int offsets = static_cast<int>(std::lround(30.0 / step));
    const fs::path dir = scratch_dir("video-search");
    const std::vector<Image> theirs = decode(dir, 0, 60, 4);
    // Frame k is at k * step: offsets 0..offsets-1 plus 6 s beyond the last.
    (void)render(dir, 0.0, static_cast<int>(std::lround(step * video_fps)), offsets + 3 * per_2s,
                 false);
    const auto ours = [&](int k) {
        std::ostringstream name;
        name << "ours_" << std::setw(2) << std::setfill('0') << k << ".png";
        auto image = read_png(dir / name.str());
        REQUIRE(image.has_value());
        return luma(half(*image));
    };
    double best = -1.0, best_offset = 0.0;
    for (int k = 0; k < offsets; ++k) {
        double sum = 0.0;
        for (int j = 0; j < 4; ++j) {
            sum += stage::compare_pictures(ours(k + j * per_2s),
                                           theirs[static_cast<std::size_t>(j)], {23, 6})
                       .f;
        }
        MESSAGE("offset " << seconds(k * step) << ": mean F " << sum / 4.0);
        if (sum / 4.0 > best) {
            best = sum / 4.0;
            best_offset = k * step;
        }
    }
    MESSAGE("best offset " << seconds(best_offset) << ": mean F " << best);
}
