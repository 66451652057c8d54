// `engine SCENE` opens the window (libs/viewer, tested in tests/viewer); here the program around
// it: without a display it says so in one line, and --frames N --screenshot FILE (a documented
// feature: a scripted picture of the window, menu included) works under an X server of the test's
// own.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <orrery/testing/png.hpp>
#include <orrery/testing/run.hpp>
#include <orrery/testing/xvfb.hpp>

namespace fs = std::filesystem;
using namespace orrery::testing;

TEST_CASE("without a display the engine says so in one line, points to --headless, exits 2") {
    const RunResult r = run_program({ORRERY_PROGRAM_ENGINE, ORRERY_WINDOW_SCENE},
                                    {.unset_env = {"DISPLAY", "WAYLAND_DISPLAY"}});
    CHECK(r.status == 2);
    CHECK(r.err.find("engine: error: cannot open a window: no display") == 0);
    CHECK(r.err.find("--headless") != std::string::npos);
    CHECK(r.err_lines() == 1);
}

TEST_CASE("--screenshot needs --frames") {
    const RunResult r =
        run_program({ORRERY_PROGRAM_ENGINE, ORRERY_WINDOW_SCENE, "--screenshot", "x.png"},
                    {.unset_env = {"DISPLAY", "WAYLAND_DISPLAY"}});
    CHECK(r.status == 2);
    CHECK(r.err == "engine: error: --screenshot needs --frames N (the frame to take)\n");
}

TEST_CASE("--frames 3 --screenshot FILE writes the window's third frame and exits 0") {
    const XvfbServer xvfb;
    if (!xvfb.running()) {
        MESSAGE("skipped: no X server: " << xvfb.why());
        return;
    }
    const fs::path png = fs::path(ORRERY_TEST_OUTPUT_DIR) / "window.png";
    fs::remove(png);
    // detect_leaks=0 only matters in the asan preset: Mesa's GLX driver leaves 112 bytes behind
    // in a library that is unloaded before exit, so LeakSanitizer can neither name nor suppress
    // them; AddressSanitizer's other checks still run.
    const RunResult r = run_program({ORRERY_PROGRAM_ENGINE, ORRERY_WINDOW_SCENE, "--frames", "3",
                                     "--screenshot", png.string(), "--no-postfx"},
                                    {.set_env = {{"DISPLAY", xvfb.display()},
                                                 {"LIBGL_ALWAYS_SOFTWARE", "1"},
                                                 {"ASAN_OPTIONS", "detect_leaks=0"}},
                                     .unset_env = {"WAYLAND_DISPLAY"}});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("screenshot written to " + png.string()) != std::string::npos);
    const auto image = read_png(png);
    REQUIRE(image.has_value());
    CHECK(image->width == 640);
    CHECK(image->height == 480);
    const auto sphere = image->at(486, 240); // the emissive red sphere (tests/viewer says why)
    CHECK(sphere.r >= 250);
    CHECK(sphere.g <= 5);
}
