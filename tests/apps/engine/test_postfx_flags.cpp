// engine --headless with the post-processing flags: the defaults are postfx::Settings{} (the same
// picture as spelling them out), --no-postfx equals bloom off + no tone curve + the sRGB curve,
// other settings change the picture, and bad values exit with 2 before anything is written. Uses a
// staged official scene; skips, saying why, without the engine or the staged data.

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include <orrery/render/image.hpp>
#include <orrery/testing/png.hpp>
#include <orrery/testing/run.hpp>

#include "staged_scenes.hpp"

namespace fs = std::filesystem;

namespace {

const std::string& engine = orrery::test::engine_program;
const fs::path& staged = orrery::test::staged_scenes;
const fs::path out_dir = ORRERY_TEST_OUTPUT_DIR;

bool available() {
    return orrery::test::engine_and_staged_scenes();
}

// Runs the engine on test_4_1 at 128x128 writing `name`.png; returns its exit status.
int run(const std::string& flags, const std::string& name) {
    const fs::path out = out_dir / (name + ".png");
    fs::remove(out);
    const auto r = orrery::testing::run_program(
        {"/bin/sh", "-c",
         "exec '" + engine + "' '" + (staged / "phase4" / "test_4_1.xml").string() +
             "' --headless --size 128x128 " + flags + " -o '" + out.string() + "'"});
    INFO(r.err);
    return r.status;
}

orrery::render::Image image(const std::string& name) {
    auto read = orrery::testing::read_png(out_dir / (name + ".png"));
    REQUIRE_MESSAGE(read.has_value(), "no picture " << name << ".png");
    return std::move(*read);
}

} // namespace

TEST_CASE("engine --headless: the post-processing flags and their defaults") {
    if (!available()) {
        return;
    }
    REQUIRE(run("", "default") == 0);
    REQUIRE(run("--bloom chain --bloom-threshold 1 --bloom-knee 0 --bloom-strength 1 "
                "--bloom-levels 5 --exposure 1 --tonemap exposure --gamma 2.2",
                "spelled_out") == 0);
    CHECK(image("default") == image("spelled_out"));
    // The plain resolve is postfx with nothing on: the same bits.
    REQUIRE(run("--no-postfx", "plain") == 0);
    REQUIRE(run("--bloom off --tonemap none --exposure 1 --gamma srgb", "postfx_plain") == 0);
    CHECK(image("plain") == image("postfx_plain"));
    CHECK_FALSE(image("plain") == image("default"));
    // Each knob reaches the picture.
    for (const char* flags :
         {"--bloom pingpong --blur-passes 4 --bloom-threshold 0.3", "--bloom-threshold 0.3",
          "--tonemap aces", "--exposure 2", "--gamma 1.8"}) {
        CAPTURE(std::string(flags));
        REQUIRE(run(flags, "changed") == 0);
        CHECK_FALSE(image("changed") == image("default"));
    }
    // Nothing in test_4_1 is brighter than luminance 1 (the default threshold): its bloom is
    // exactly zero, so turning it off changes nothing.
    REQUIRE(run("--bloom off", "no_bloom") == 0);
    CHECK(image("no_bloom") == image("default"));
}

TEST_CASE("engine --headless: a bad post-processing value exits with 2 and writes nothing") {
    if (!available()) {
        return;
    }
    for (const char* flags : {"--bloom gaussian", "--tonemap filmic", "--gamma 0", "--gamma -2",
                              "--exposure 0", "--bloom-threshold -1", "--blur-passes 65",
                              "--bloom-levels 0", "--blur-offset 0", "--bloom-knee nan"}) {
        CAPTURE(std::string(flags));
        CHECK(run(flags, "bad") == 2);
        CHECK_FALSE(fs::exists(out_dir / "bad.png"));
    }
}
