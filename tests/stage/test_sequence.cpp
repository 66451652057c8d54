// stage::FramePattern: the output names of a sequence, and the folders checked before rendering.
#include <orrery/stage/sequence.hpp>

#include <doctest/doctest.h>

#include <filesystem>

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
