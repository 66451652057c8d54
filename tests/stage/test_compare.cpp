// The conformance metric (<orrery/stage/compare.hpp>) on pictures whose figures can be counted by
// hand: identical pictures, a 1-px shift inside and outside the tolerance, a missing object, a
// colour change, and a window capture with a title bar whose client area has to be found.

#include <doctest/doctest.h>

#include <orrery/stage/compare.hpp>

using orrery::render::Image;
using namespace orrery::stage;

namespace {

Image black(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            image.set(x, y, {0, 0, 0, 255});
        }
    }
    return image;
}

void fill(Image& image, int x0, int y0, int w, int h, Image::Pixel p) {
    for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x) {
            image.set(x, y, p);
        }
    }
}

// Two 10x10 squares and a one-pixel line on 64x64 black.
Image scene(int dx = 0) {
    Image image = black(64, 64);
    fill(image, 5 + dx, 5, 10, 10, {200, 200, 0, 255});
    fill(image, 40 + dx, 30, 10, 10, {0, 87, 184, 255});
    fill(image, 2 + dx, 50, 60, 1, {255, 255, 255, 255});
    return image;
}

} // namespace

TEST_CASE("compare: identical pictures score 1 with no colour difference") {
    const Image a = scene();
    const Comparison c = compare_pictures(a, a);
    CHECK(c.f == 1.0);
    CHECK(c.precision == 1.0);
    CHECK(c.recall == 1.0);
    CHECK(c.colour == 0.0);
    CHECK(c.ours == 100 + 100 + 60);
    CHECK(c.theirs == c.ours);
    CHECK(c.compared_width == 64);
}

TEST_CASE("compare: a 1-px shift is within the default tolerance, not with tolerance 0") {
    const Image ours = scene(1);
    const Image theirs = scene();
    CHECK(compare_pictures(ours, theirs).f == 1.0);
    // Tolerance 0: of our 10-wide squares one column lies outside theirs (2 x 10 pixels), and
    // of the line, its last pixel: precision = recall = (260 - 21) / 260.
    const Comparison strict = compare_pictures(ours, theirs, {}, {.tolerance = 0});
    CHECK(strict.precision == doctest::Approx(239.0 / 260.0));
    CHECK(strict.recall == doctest::Approx(239.0 / 260.0));
}

TEST_CASE("compare: a missing object costs recall, an extra one precision") {
    Image ours = scene();
    fill(ours, 40, 30, 10, 10, {0, 0, 0, 255}); // the blue square is missing
    const Comparison missing = compare_pictures(ours, scene());
    CHECK(missing.precision == 1.0);
    CHECK(missing.recall == doctest::Approx(160.0 / 260.0));
    CHECK(missing.f == doctest::Approx(2 * (160.0 / 260.0) / (1 + 160.0 / 260.0)));
    const Comparison extra = compare_pictures(scene(), ours);
    CHECK(extra.recall == 1.0);
    CHECK(extra.precision == doctest::Approx(160.0 / 260.0));
}

TEST_CASE("compare: a colour change is measured over the reference's foreground") {
    Image ours = scene();
    fill(ours, 5, 5, 10, 10, {210, 190, 0, 255}); // +10 red, -10 green on 100 of 260 pixels
    const Comparison c = compare_pictures(ours, scene());
    CHECK(c.f == 1.0);
    CHECK(c.colour == doctest::Approx(100.0 * 20.0 / (260.0 * 3.0)));
}

TEST_CASE("compare: the client area of a window capture with a title bar is found") {
    const Image ours = scene();
    // A 66x96 capture: 1-px grey border, a 31-px white title bar with black "text", our
    // picture at (1, 31), as the course's Windows screenshots.
    Image capture(66, 96);
    fill(capture, 0, 0, 66, 96, {47, 47, 47, 255});
    fill(capture, 1, 0, 64, 31, {255, 255, 255, 255});
    fill(capture, 8, 10, 30, 8, {0, 0, 0, 255});
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            capture.set(1 + x, 31 + y, ours.at(x, y));
        }
    }
    const auto found = find_client_area(ours, capture);
    REQUIRE(found.ok());
    CHECK(*found == Placement{1, 31});
    const Comparison c = compare_pictures(ours, capture, *found);
    CHECK(c.f == 1.0);
    CHECK(c.colour == 0.0);
    // At the nominal (0, 0) the title bar lies over the picture.
    CHECK(compare_pictures(ours, capture).f < 0.5);

    const Image panel = difference_picture(ours, capture, *found);
    CHECK(panel.width == 3 * 64);
    CHECK(panel.at(64 + 6, 6) == Image::Pixel{200, 200, 0, 255});
    CHECK(panel.at(128 + 6, 6) == Image::Pixel{0, 0, 0, 255});
}

TEST_CASE("compare: a hand-cropped capture keeps the missing rows out of the counts") {
    const Image ours = scene();
    Image capture = black(64, 60); // the bottom 4 rows were cropped away
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 64; ++x) {
            capture.set(x, y, ours.at(x, y));
        }
    }
    const Comparison c = compare_pictures(ours, capture);
    CHECK(c.compared_height == 60);
    CHECK(c.f == 1.0);
}

TEST_CASE("compare: a capture far larger than the picture is an error, bad options a "
          "precondition") {
    const Image ours = scene();
    const auto found = find_client_area(ours, black(64 + 65, 64));
    REQUIRE_FALSE(found.ok());
    CHECK(found.error().message.find("at most 64 px larger") != std::string::npos);
    CHECK_THROWS_AS((void)compare_pictures(ours, ours, {}, {.tolerance = -1}),
                    orrery::PreconditionError);
    CHECK_THROWS_AS((void)compare_pictures(Image{}, ours), orrery::PreconditionError);
}
