// engine --headless -o out.mp4: the frames piped to ffmpeg as H.264 yuv420p. ffprobe reads the
// frame count, size, codec, pixel format and duration back; a decoded frame is compared with the
// PNG path's picture of the same frame. Tolerance: mean channel difference <= 3 of 255, and at
// most 2 % of the pixels off by more than 16. Why: at crf 17 x264 is about visually lossless on
// flat colour, so the mean stays near 1; yuv420p keeps one colour per 2x2 pixels, so the pixels
// along the edges of the saturated red sphere change a lot (no max is checked), and those edges
// are under 2 % of the picture. A wrong frame, size or colour conversion moves the mean far more.
// Without ffmpeg or the window scene the cases skip, saying why.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <orrery/testing/files.hpp>
#include <orrery/testing/image_compare.hpp>
#include <orrery/testing/png.hpp>
#include <orrery/testing/run.hpp>

namespace fs = std::filesystem;
using orrery::testing::run_program;

namespace {

const std::string engine = ORRERY_PROGRAM_ENGINE;
const fs::path scene = ORRERY_WINDOW_SCENE;

bool have(const char* program) {
    return run_program({"/bin/sh", "-c", std::string("command -v ") + program}).status == 0;
}

bool available() {
    if (scene.empty()) {
        MESSAGE("skipped: this build has no window test scene (it needs the generator)");
        return false;
    }
    if (!have("ffmpeg") || !have("ffprobe")) {
        MESSAGE("skipped: ffmpeg / ffprobe are not installed (Debian: ffmpeg)");
        return false;
    }
    return true;
}

// The value of `key=` in ffprobe's `default=nw=1` output.
std::string probe_value(const std::string& out, const std::string& key) {
    const std::size_t at = out.find(key + "=");
    if (at == std::string::npos) {
        return "";
    }
    const std::size_t start = at + key.size() + 1;
    return out.substr(start, out.find('\n', start) - start);
}

} // namespace

TEST_CASE("engine --headless -o out.mp4: ffprobe reads N frames of the size at the frame rate") {
    if (!available()) {
        return;
    }
    const fs::path dir = orrery::testing::scratch_dir("video");
    const fs::path video = dir / "out.mp4";
    const auto r =
        run_program({engine, scene.string(), "--headless", "--size", "160x120", "--frames", "10",
                     "--fps", "5", "--time", "1", "-o", video.string()});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.find("10/10 frames") != std::string::npos); // the progress bar
    const auto probe = run_program({"ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                    "v:0", "-show_entries",
                                    "stream=codec_name,width,height,pix_fmt,nb_read_frames:"
                                    "format=duration",
                                    "-of", "default=nw=1", video.string()});
    INFO(probe.out);
    REQUIRE(probe.status == 0);
    CHECK(probe_value(probe.out, "codec_name") == "h264");
    CHECK(probe_value(probe.out, "width") == "160");
    CHECK(probe_value(probe.out, "height") == "120");
    CHECK(probe_value(probe.out, "pix_fmt") == "yuv420p");
    CHECK(probe_value(probe.out, "nb_read_frames") == "10");
    CHECK(std::stod(probe_value(probe.out, "duration")) == doctest::Approx(2.0).epsilon(0.02));
    // +faststart: the index (moov) comes before the media data (mdat).
    const std::string bytes = orrery::testing::read_text(video);
    CHECK(bytes.find("moov") < bytes.find("mdat"));
    // Nothing else left in the folder: no temporary, no log.
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);

    // Frame 3 decoded against the PNG path's frame 3 (time 1 + 3 / 5).
    const fs::path png = dir / "frame3.png";
    REQUIRE(run_program({engine, scene.string(), "--headless", "--size", "160x120", "--time", "1.6",
                         "-o", png.string()})
                .status == 0);
    const fs::path decoded = dir / "decoded3.png";
    REQUIRE(run_program({"ffmpeg", "-v", "error", "-i", video.string(), "-vf", "select=eq(n\\,3)",
                         "-frames:v", "1", decoded.string()})
                .status == 0);
    const auto a = orrery::testing::read_png(png);
    const auto b = orrery::testing::read_png(decoded);
    REQUIRE(a.has_value());
    REQUIRE(b.has_value());
    REQUIRE(b->width == a->width);
    REQUIRE(b->height == a->height);
    const auto diff = orrery::testing::compare_images(*a, *b);
    CHECK(diff.mean <= 3.0);
    CHECK(diff.over_16 <= 0.02);
}

TEST_CASE("engine -o out.mp4 without ffmpeg: an error naming the package, before rendering") {
    if (scene.empty()) {
        MESSAGE("skipped: this build has no window test scene (it needs the generator)");
        return;
    }
    const fs::path dir = orrery::testing::scratch_dir("video_no_ffmpeg");
    const fs::path empty = dir / "bin";
    fs::create_directories(empty);
    // The scene is not even read: a missing scene would be the second error, not the first.
    const auto r = run_program({engine, (dir / "no_such_scene.xml").string(), "--headless",
                                "--frames", "3", "-o", (dir / "out.mp4").string()},
                               {.set_env = {{"PATH", empty.string()}}});
    CHECK(r.status == 2);
    CHECK(r.err.find("'ffmpeg'") != std::string::npos);
    CHECK(r.err.find("apt install ffmpeg") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out.mp4"));
}

TEST_CASE("engine -o out.mp4 when ffmpeg fails: exit 2 with ffmpeg's message, no file left") {
    if (scene.empty()) {
        MESSAGE("skipped: this build has no window test scene (it needs the generator)");
        return;
    }
    const fs::path dir = orrery::testing::scratch_dir("video_ffmpeg_fails");
    // An ffmpeg that writes part of the output, complains and fails.
    const fs::path bin = dir / "bin";
    orrery::testing::write_text(bin / "ffmpeg", "#!/bin/sh\n"
                                                "for last; do :; done\n"
                                                "printf partial > \"$last\"\n"
                                                "head -c 1000 > /dev/null\n"
                                                "echo 'Unknown encoder libx264' >&2\n"
                                                "exit 1\n");
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    const fs::path out = dir / "out" / "video.mp4";
    fs::create_directories(out.parent_path());
    const auto r = run_program({engine, scene.string(), "--headless", "--size", "64x64", "--frames",
                                "4", "-o", out.string()},
                               {.set_env = {{"PATH", bin.string() + ":/usr/bin:/bin"}}});
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("Unknown encoder libx264") != std::string::npos);
    CHECK(r.err.find(out.string()) != std::string::npos);
    CHECK(fs::is_empty(out.parent_path())); // no video, no temporary, no log

    // An odd size cannot be yuv420p: refused before rendering, naming the size.
    const auto odd = run_program({engine, scene.string(), "--headless", "--size", "65x64",
                                  "--frames", "2", "-o", out.string()},
                                 {.set_env = {{"PATH", bin.string() + ":/usr/bin:/bin"}}});
    CHECK(odd.status == 2);
    CHECK(odd.err.find("65x64") != std::string::npos);
    CHECK(fs::is_empty(out.parent_path()));
}
