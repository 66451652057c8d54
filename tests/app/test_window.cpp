// The window mode, end to end: the engine opens a real window under its own Xvfb (xvfb-run), so
// no display is needed, renders a fixed number of frames (--frames) of
// tests/app/data/window_test.xml and writes the last one (--screenshot); the tests read the PNG
// back.

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <orrery/render/headless_context.hpp>
#include <orrery/render/image.hpp>

#include "image_check.hpp"
#include "scene_bridge.hpp"

namespace fs = std::filesystem;
using orrery::render::Image;

namespace {

const fs::path output_dir = ORRERY_TEST_OUTPUT_DIR;

struct Run {
    int status = -1;
    std::string output;
};

// Runs a shell command, capturing stdout and stderr.
Run run(const std::string& command) {
    Run r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    REQUIRE(pipe != nullptr);
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) {
        r.output += buffer;
    }
    const int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

// The engine in a fresh X server of its own. LIBGL_ALWAYS_SOFTWARE keeps Mesa on llvmpipe.
Run run_window(const std::string& arguments) {
    REQUIRE_MESSAGE(run("command -v xvfb-run").status == 0,
                    "xvfb-run is missing (Debian package xvfb, in scripts/deps.txt)");
    // flock: ctest runs tests in parallel, and two `xvfb-run -a` starting at once can pick the
    // same display number. detect_leaks=0 (only matters in the asan preset): Mesa's GLX driver
    // leaves 112 bytes behind in a library that is unloaded before exit, so LeakSanitizer can
    // neither name nor suppress them; AddressSanitizer's other checks still run in the engine.
    return run("ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" "
               "LIBGL_ALWAYS_SOFTWARE=1 flock /tmp/orrery-xvfb-run.lock xvfb-run -a -s "
               "'-screen 0 1280x1024x24' '" +
               std::string(ORRERY_ENGINE_EXE) + "' '" + ORRERY_WINDOW_SCENE + "' " + arguments);
}

Image screenshot(const std::string& name, const std::string& extra) {
    const fs::path png = output_dir / (name + ".png");
    fs::remove(png);
    const Run r = run_window("--frames 3 --screenshot '" + png.string() + "' " + extra);
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(r.output.find("screenshot written to") != std::string::npos);
    auto image = orrery::render::read_image(png);
    REQUIRE_MESSAGE(image.ok(), image.error().describe());
    return *image;
}

// The red sphere's centre: world (2, 0, 0) seen from z = 5 with a 60 degree vertical field of
// view on a 640 x 480 window lands at column 320 + 2 / (5 tan 30 deg * 4/3) * 320 = 486.
constexpr int sphere_x = 486;
constexpr int sphere_y = 240;

// The title bar of the menu (ImGui's dark style: a blue bar at the top of a window placed at
// (10, 10)): the share of pixels in the strip x 14..300, y 12..24 that are clearly blue.
double menu_title_share(const Image& image) {
    int blue = 0;
    int total = 0;
    for (int y = 12; y <= 24; ++y) {
        for (int x = 14; x <= 300; ++x) {
            const auto p = image.at(x, y);
            blue += p.b > p.r + 30 ? 1 : 0;
            ++total;
        }
    }
    return static_cast<double>(blue) / total;
}

} // namespace

TEST_CASE("the window shows the scene and the menu") {
    const Image image = screenshot("window_menu", "--no-postfx");
    REQUIRE(image.width == 640);
    REQUIRE(image.height == 480);
    const auto centre = image.at(sphere_x, sphere_y);
    CHECK(centre.r >= 250); // emissive (1, 0, 0) comes out of the sRGB resolve as (255, 0, 0)
    CHECK(centre.g <= 5);
    CHECK(centre.b <= 5);
    CHECK(image.at(630, 470) == Image::Pixel{0, 0, 0, 255}); // background
    CHECK(menu_title_share(image) > 0.6);
}

TEST_CASE("every menu section draws (all open, the scene tree too)") {
    const Image image = screenshot("window_menu_expanded", "--menu-expanded --no-postfx");
    // The menu grew downwards past the sections that are open by default (about 440 px then):
    // rows near the bottom of the 480 px window, in the menu's column, are menu pixels now.
    int menu_rows = 0;
    for (int y = 440; y < 470; ++y) {
        const auto p = image.at(200, y);
        menu_rows += (p.r > 0 || p.g > 0 || p.b > 0) ? 1 : 0;
    }
    CHECK(menu_rows >= 25);
    CHECK(image.at(sphere_x, sphere_y).r >= 250); // the scene still shows beside it
}

TEST_CASE("resizing the window resizes the picture with it") {
    // After the first frame the window becomes 320 x 240 (half size): the last frame is drawn
    // at that size, the sphere at half the coordinates, still round and red.
    const Image image = screenshot("window_resized", "--no-menu --no-postfx --resize 320x240");
    REQUIRE(image.width == 320);
    REQUIRE(image.height == 240);
    CHECK(image.at(sphere_x / 2, sphere_y / 2).r >= 250);
    CHECK(image.at(sphere_x / 2, sphere_y / 2).g <= 5);
    // The sphere's right edge: seen from the eye it spans asin(1 / sqrt(29)) = 10.7 deg around
    // atan(2 / 5) = 21.8 deg, so the edge is at 5 tan(32.5 deg) = 3.19 units, column
    // 160 + 3.19 / (5 tan 30 deg * 4/3) * 160 = 292 at 320 px: red at 285, background at 300.
    CHECK(image.at(285, sphere_y / 2).r >= 250);
    CHECK(image.at(300, sphere_y / 2).r == 0);
}

TEST_CASE("--no-menu leaves the menu's place to the scene") {
    const Image image = screenshot("window_no_menu", "--no-menu --no-postfx");
    CHECK(image.at(sphere_x, sphere_y).r >= 250);
    CHECK(menu_title_share(image) == 0.0);
}

namespace {

// The window's picture (menu hidden, time stopped at 1.5 s) against the offscreen path's at the
// same instant. Both are Mesa's llvmpipe (through GLX and OSMesa): the same rasteriser and shader
// compiler, so the pictures agree exactly in practice; the thresholds allow a few edge pixels.
void check_same_frame(const std::string& name, const std::string& flags,
                      const orrery::engine::PostProcessing* post) {
    const Image window = screenshot(name, "--no-menu --pause --time 1.5 " + flags);
    auto context = orrery::render::HeadlessContext::create(640, 480);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    auto loaded = orrery::engine::load_scene_and_models(ORRERY_WINDOW_SCENE);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    const auto rendered = orrery::engine::render_offscreen(*loaded, 1.5, 640, 480, post);
    REQUIRE_MESSAGE(rendered.ok(), rendered.error().describe());
    const Image& headless = *rendered;
    REQUIRE(headless.width == window.width);
    REQUIRE(headless.height == window.height);
    const auto diff = orrery::app_testing::compare_images(window, headless);
    INFO(name << ": max " << diff.max << ", mean " << diff.mean << ", over 16 " << diff.over_16);
    if (diff.max > 0) {
        (void)orrery::render::write_png(headless, output_dir / (name + ".headless.png"));
        (void)orrery::render::write_png(diff.difference, output_dir / (name + ".diff.png"));
    }
    CHECK(diff.mean <= 0.5);
    CHECK(diff.over_16 <= 0.001);
}

} // namespace

TEST_CASE("the window draws the frame the offscreen path draws at the same time") {
    check_same_frame("window_frame", "--no-postfx", nullptr);
}

#if ORRERY_ENGINE_POSTFX
TEST_CASE("with post-processing too (the window's default: postfx's default settings)") {
    const orrery::engine::PostProcessing defaults{};
    check_same_frame("window_frame_postfx", "", &defaults);
    // The emissive red sphere went through the tone curve (1 - exp(-1), gamma 2.2: about 207)
    // and its bloom: still red, no longer the plain resolve's 255.
    // The command line's post-processing flags set the window's start settings, as they do for
    // --headless.
    orrery::engine::PostProcessing flagged{};
    flagged.bloom = orrery::postfx::BloomMode::PingPong;
    flagged.exposure = 4.0f;
    flagged.tone_mapper = orrery::postfx::ToneMapper::Reinhard;
    check_same_frame("window_frame_flags", "--bloom pingpong --exposure 4 --tonemap reinhard",
                     &flagged);
    const Image image = screenshot("window_postfx", "--no-menu --pause --time 1.5");
    const auto centre = image.at(sphere_x, sphere_y);
    CHECK(centre.r >= 180);
    CHECK(centre.r <= 245);
    CHECK(centre.g <= 40);
}
#endif

TEST_CASE("without a display the engine says so in one line, points to --headless, exits 2") {
    const Run r = run("env -u DISPLAY -u WAYLAND_DISPLAY '" + std::string(ORRERY_ENGINE_EXE) +
                      "' '" + ORRERY_WINDOW_SCENE + "'");
    CHECK(r.status == 2);
    CHECK(r.output.find("no display") != std::string::npos);
    CHECK(r.output.find("--headless") != std::string::npos);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
}
