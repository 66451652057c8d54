// stage::FramePattern: the output names of a sequence, and the folders checked before rendering;
// PngSequence (the background writer) and encode_png().
#include <orrery/stage/sequence.hpp>

#include <orrery/stage/image_file.hpp>

#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "scene_files.hpp"

using namespace orrery::stage;

TEST_CASE("a single picture takes its path literally, percent signs and all") {
    const auto p = FramePattern::parse("out_%d_100%.png", false);
    REQUIRE(p.ok());
    CHECK(p->path(0) == "out_%d_100%.png");
    CHECK(p->path(5) == "out_%d_100%.png");
}

TEST_CASE("a sequence numbers frames with %d or %0Nd, and reads %% as a percent sign") {
    const auto plain = FramePattern::parse("frames/f%d.png", true);
    REQUIRE(plain.ok());
    CHECK(plain->path(0) == "frames/f0.png");
    CHECK(plain->path(1234) == "frames/f1234.png");
    const auto padded = FramePattern::parse("f_%04d_100%%.png", true);
    REQUIRE(padded.ok());
    CHECK(padded->path(7) == "f_0007_100%.png");
    CHECK(padded->path(123456) == "f_123456_100%.png"); // wider than the field: all digits
    const auto widest = FramePattern::parse("%012d.png", true);
    REQUIRE(widest.ok());
    CHECK(widest->path(42) == "000000000042.png");
}

TEST_CASE("a bad pattern is refused with what is wrong, and absurd widths do not crash") {
    const struct {
        const char* pattern;
        const char* why;
    } cases[] = {
        {"out.png", "it has none"},
        {"out_%d_%d.png", "it has more than one"},
        {"out_%s.png", "only %d, %0Nd and %% may follow a percent sign"},
        {"out_%.png", "only %d, %0Nd and %% may follow a percent sign"},
        {"out_%", "only %d, %0Nd and %% may follow a percent sign"},
        {"out_%4d.png", "the width must be written %0Nd"},
        {"o_%4294967296d.png", "the width must be written %0Nd"},
        {"o_%04294967296d.png", "the width is too large"},
        {"o_%013d.png", "the width is too large"},
        {"", "the output path is empty"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.pattern);
        const auto p = FramePattern::parse(c.pattern, true);
        REQUIRE_FALSE(p.ok());
        CHECK(p.error().message.find(c.why) != std::string::npos);
        CHECK(p.error().message.find("-o:") == 0);
    }
}

TEST_CASE("every frame's folder is checked before anything is rendered") {
    const auto dir = orrery::stage::testing::scratch_dir("folders");
    std::filesystem::create_directories(dir / "take_0");
    std::filesystem::create_directories(dir / "take_1");
    const auto per_folder = FramePattern::parse((dir / "take_%d/frame.png").string(), true);
    REQUIRE(per_folder.ok());
    CHECK(per_folder->check_folders(0, 2).ok());
    const auto missing = per_folder->check_folders(0, 3);
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().file == (dir / "take_2/frame.png").string());
    CHECK(missing.error().message ==
          "output folder '" + (dir / "take_2").string() + "' does not exist");
    // Shards check only their own frames.
    CHECK(per_folder->check_folders(1, 1).ok());
    const auto flat = FramePattern::parse((dir / "nowhere/f_%03d.png").string(), true);
    REQUIRE(flat.ok());
    CHECK_FALSE(flat->check_folders(0, 1000000).ok());
}

namespace {

orrery::render::Image gradient(int w, int h, int seed) {
    orrery::render::Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            image.set(x, y,
                      {static_cast<std::uint8_t>(x * 7 + seed), static_cast<std::uint8_t>(y * 5),
                       static_cast<std::uint8_t>(seed), 255});
        }
    }
    return image;
}

} // namespace

TEST_CASE("PngSequence writes every frame, in the background, as it was when handed over") {
    const auto dir = orrery::stage::testing::scratch_dir("png_sequence");
    const auto pattern = FramePattern::parse((dir / "f_%02d.png").string(), true);
    REQUIRE(pattern.ok());
    std::vector<orrery::render::Image> frames;
    {
        PngSequence sink(*pattern, 1); // a queue of one: write() waits for the worker
        for (int i = 0; i < 6; ++i) {
            frames.push_back(gradient(17, 9, i * 30));
            orrery::render::Image handed = frames.back();
            REQUIRE(sink.write(i, handed).ok());
            handed.set(0, 0, {1, 2, 3, 4}); // the sink copied it: changing it now changes nothing
        }
        REQUIRE(sink.finish().ok());
    }
    for (int i = 0; i < 6; ++i) {
        const auto path = pattern->path(i);
        CAPTURE(path.string());
        const auto read = read_image(path);
        REQUIRE(read.ok());
        CHECK(*read == frames[static_cast<std::size_t>(i)]);
    }
}

TEST_CASE(
    "PngSequence reports a failed write by the next write() or by finish(), naming the file") {
    const auto dir = orrery::stage::testing::scratch_dir("png_sequence_fail");
    // The folder is missing (render_sequence's callers check folders first; a folder removed
    // while rendering is what this stands for).
    const auto pattern = FramePattern::parse((dir / "gone" / "f_%d.png").string(), true);
    REQUIRE(pattern.ok());
    PngSequence sink(*pattern, 2);
    const orrery::render::Image image = gradient(4, 4, 0);
    orrery::Status status = sink.write(0, image);
    for (int i = 1; i < 50 && status.ok(); ++i) {
        status = sink.write(i, image); // fails once the worker has tried frame 0
    }
    const orrery::Status finished = sink.finish();
    REQUIRE_FALSE(finished.ok());
    CHECK(finished.error().file == (dir / "gone" / "f_0.png").string());
    if (!status.ok()) {
        CHECK(status.error().file == (dir / "gone" / "f_0.png").string());
    }
    CHECK_FALSE(std::filesystem::exists(dir / "gone"));
}

TEST_CASE("encode_png writes what decode_image reads back, at every level") {
    const orrery::render::Image image = gradient(33, 7, 99);
    for (int level = 0; level <= 9; ++level) {
        CAPTURE(level);
        const auto png = encode_png(image, level);
        REQUIRE(png.ok());
        const auto back = decode_image(*png, "memory");
        REQUIRE(back.ok());
        CHECK(*back == image);
    }
    CHECK_FALSE(encode_png(orrery::render::Image(0, 0)).ok());
    CHECK_THROWS_AS((void)encode_png(image, 10), orrery::PreconditionError);
}
