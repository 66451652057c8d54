// The viewer in a real window, in this process, under an X server of the test's own (xvfb):
// the scene and the menu, every menu section open, a resize, and the same frame as the offscreen
// path draws. LIBGL_ALWAYS_SOFTWARE keeps Mesa on llvmpipe.

#include <orrery/viewer/viewer.hpp>

#include <doctest/doctest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include <orrery/render/headless_context.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>
#include <orrery/testing/image_compare.hpp>
#include <orrery/testing/png.hpp>
#include <orrery/testing/xvfb.hpp>

using namespace orrery;
using render::Image;

namespace {

// The red sphere's centre: world (2, 0, 0) seen from z = 5 with a 60 degree vertical field of
// view on a 640 x 480 window lands at column 320 + 2 / (5 tan 30 deg * 4/3) * 320 = 486.
constexpr int sphere_x = 486;
constexpr int sphere_y = 240;

bool display_ready() {
    return testing::in_process_display_ready();
}

viewer::Viewer open(const viewer::ViewerOptions& options) {
    auto opened = viewer::Viewer::open(ORRERY_WINDOW_SCENE, options);
    REQUIRE_MESSAGE(opened.ok(), opened.error().describe());
    return std::move(opened).value();
}

// Steps `frames` frames and returns the last as shown.
Image run_frames(viewer::Viewer& v, int frames) {
    Image shot;
    for (int i = 0; i < frames; ++i) {
        auto more = v.step(i + 1 == frames ? &shot : nullptr);
        REQUIRE_MESSAGE(more.ok(), more.error().describe());
    }
    return shot;
}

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

bool red(Image::Pixel p) {
    return p.r >= 250 && p.g <= 5 && p.b <= 5;
}

} // namespace

TEST_CASE("the window shows the scene and the menu") {
    if (!display_ready()) {
        return;
    }
    viewer::Viewer v = open({.post = std::nullopt});
    const Image image = run_frames(v, 3);
    REQUIRE(image.width == 640);
    REQUIRE(image.height == 480);
    CHECK(red(image.at(sphere_x, sphere_y))); // emissive (1, 0, 0) through the sRGB resolve
    CHECK(image.at(630, 470) == Image::Pixel{0, 0, 0, 255}); // background
    CHECK(menu_title_share(image) > 0.6);
}

TEST_CASE("every menu section draws (all open, the scene tree too)") {
    if (!display_ready()) {
        return;
    }
    viewer::Viewer v = open({.post = std::nullopt});
    v.menu().expand_all = true;
    const Image image = run_frames(v, 3);
    // The menu grew downwards past the sections that are open by default (about 440 px then):
    // rows near the bottom of the 480 px window, in the menu's column, are menu pixels now.
    int menu_rows = 0;
    for (int y = 440; y < 470; ++y) {
        const auto p = image.at(200, y);
        menu_rows += (p.r > 0 || p.g > 0 || p.b > 0) ? 1 : 0;
    }
    CHECK(menu_rows >= 25);
    CHECK(red(image.at(sphere_x, sphere_y))); // the scene still shows beside it
}

TEST_CASE("resizing the window resizes the picture with it") {
    if (!display_ready()) {
        return;
    }
    viewer::Viewer v = open({.menu = false, .post = std::nullopt});
    (void)run_frames(v, 1);
    v.window().set_size(320, 240);
    // The new size arrives with the window system's events, within a few frames.
    Image image;
    for (int i = 0; i < 20 && image.width != 320; ++i) {
        image = run_frames(v, 1);
    }
    REQUIRE(image.width == 320);
    REQUIRE(image.height == 240);
    CHECK(red(image.at(sphere_x / 2, sphere_y / 2)));
    // The sphere's right edge: seen from the eye it spans asin(1 / sqrt(29)) = 10.7 deg around
    // atan(2 / 5) = 21.8 deg, so the edge is at 5 tan(32.5 deg) = 3.19 units, column
    // 160 + 3.19 / (5 tan 30 deg * 4/3) * 160 = 292 at 320 px: red at 285, background at 300.
    CHECK(red(image.at(285, sphere_y / 2)));
    CHECK(image.at(300, sphere_y / 2).r == 0);
}

TEST_CASE("without the menu the scene has the whole window") {
    if (!display_ready()) {
        return;
    }
    viewer::Viewer v = open({.menu = false, .post = std::nullopt});
    const Image image = run_frames(v, 3);
    CHECK(red(image.at(sphere_x, sphere_y)));
    CHECK(menu_title_share(image) == 0.0);
}

TEST_CASE("a fixed frame count stops the viewer and writes the last frame") {
    if (!display_ready()) {
        return;
    }
    const std::filesystem::path png = std::filesystem::path(ORRERY_TEST_OUTPUT_DIR) / "last.png";
    std::filesystem::remove(png);
    viewer::Viewer v = open({.post = std::nullopt, .frames = 3, .screenshot = png});
    int steps = 0;
    for (;;) {
        auto more = v.step();
        REQUIRE_MESSAGE(more.ok(), more.error().describe());
        ++steps;
        if (!*more) {
            break;
        }
        REQUIRE(steps < 10);
    }
    CHECK(steps == 3);
    // Three frames of 1/60 s: the scene time is exactly 0.05 s now.
    CHECK(v.menu().time == doctest::Approx(3.0 / 60.0));
    const auto written = testing::read_png(png);
    REQUIRE(written.has_value());
    CHECK(written->width == 640);
    CHECK(red(written->at(sphere_x, sphere_y)));
}

namespace {

// The window's picture (menu hidden, time stopped at 1.5 s) against the offscreen path's at the
// same instant. Both are Mesa's llvmpipe (through GLX and OSMesa): the same rasteriser and shader
// compiler, so the pictures agree exactly in practice; the thresholds allow a few edge pixels.
void check_same_frame(const std::optional<postfx::Settings>& post) {
    Image window;
    {
        viewer::Viewer v = open({.start_time = 1.5, .paused = true, .menu = false, .post = post});
        window = run_frames(v, 3);
    } // the window and its GL context are gone before OSMesa's is made
    auto context = render::HeadlessContext::create(640, 480);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    auto loaded = stage::load_scene(ORRERY_WINDOW_SCENE);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    const auto rendered = stage::render_offscreen(*loaded, {.time = 1.5, .post = post}, 640, 480);
    REQUIRE_MESSAGE(rendered.ok(), rendered.error().describe());
    REQUIRE(rendered->width == window.width);
    REQUIRE(rendered->height == window.height);
    const auto diff = testing::compare_images(window, *rendered);
    INFO("max " << diff.max << ", mean " << diff.mean << ", over 16 " << diff.over_16);
    if (diff.max > 0) {
        const std::filesystem::path out = ORRERY_TEST_OUTPUT_DIR;
        (void)testing::write_png(window, out / "same_frame.window.png");
        (void)testing::write_png(*rendered, out / "same_frame.headless.png");
    }
    CHECK(diff.mean <= 0.5);
    CHECK(diff.over_16 <= 0.001);
}

} // namespace

TEST_CASE("the window draws the frame the offscreen path draws at the same time") {
    if (!display_ready()) {
        return;
    }
    check_same_frame(std::nullopt);
}

TEST_CASE("with post-processing too: the defaults, and other settings the menu starts with") {
    if (!display_ready()) {
        return;
    }
    check_same_frame(postfx::Settings{});
    postfx::Settings flagged{};
    flagged.bloom = postfx::BloomMode::PingPong;
    flagged.exposure = 4.0f;
    flagged.tone_mapper = postfx::ToneMapper::Reinhard;
    check_same_frame(flagged);
}

TEST_CASE("without a display the viewer says so and points to --headless") {
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    auto opened = viewer::Viewer::open(ORRERY_WINDOW_SCENE, {});
    REQUIRE_FALSE(opened.ok());
    CHECK(opened.error().message.find("no display") != std::string::npos);
    CHECK(opened.error().message.find("--headless") != std::string::npos);
}
