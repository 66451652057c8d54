// orrery-compare as a student runs it: two PNG files in, the figures out, the exit status says
// whether the thresholds hold. The pictures are drawn here so every figure can be counted.

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include <orrery/testing/files.hpp>
#include <orrery/testing/png.hpp>
#include <orrery/testing/run.hpp>

using orrery::render::Image;
using namespace orrery::testing;

namespace {

const std::string program = ORRERY_PROGRAM_COMPARE;

void fill(Image& image, int x0, int y0, int w, int h, Image::Pixel p) {
    for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x) {
            image.set(x, y, p);
        }
    }
}

// A 64x64 picture: black, a yellow 10x10 square at (5 + dx, 5), a blue one at (40 + dx, 30).
Image picture(int dx = 0, bool blue = true, Image::Pixel yellow = {200, 200, 0, 255}) {
    Image image(64, 64);
    fill(image, 0, 0, 64, 64, {0, 0, 0, 255});
    fill(image, 5 + dx, 5, 10, 10, yellow);
    if (blue) {
        fill(image, 40 + dx, 30, 10, 10, {0, 87, 184, 255});
    }
    return image;
}

std::filesystem::path save(const std::filesystem::path& dir, const std::string& name,
                           const Image& image) {
    const std::filesystem::path path = dir / name;
    REQUIRE(write_png(image, path));
    return path;
}

RunResult compare(const std::vector<std::string>& args) {
    std::vector<std::string> argv{program};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_program(argv);
}

} // namespace

TEST_CASE("orrery-compare: identical pictures pass every threshold") {
    const auto dir = scratch_dir("identical");
    const auto a = save(dir, "a.png", picture());
    const RunResult run =
        compare({a.string(), a.string(), "--min-f", "0.999", "--max-colour", "0"});
    CHECK(run.status == 0);
    CHECK(run.out.find("F 1.000 (precision 1.000, recall 1.000), mean colour difference 0.0") !=
          std::string::npos);
}

TEST_CASE("orrery-compare: a 1-px shift is within --tolerance 2, not within 0") {
    const auto dir = scratch_dir("shift");
    const auto ours = save(dir, "ours.png", picture(1));
    const auto theirs = save(dir, "theirs.png", picture());
    CHECK(compare({ours.string(), theirs.string(), "--min-f", "1"}).status == 0);
    // Tolerance 0: one column of each square (20 of 200 pixels) is unmatched on either side.
    const RunResult strict =
        compare({ours.string(), theirs.string(), "--tolerance", "0", "--min-f", "0.95"});
    CHECK(strict.status == 1);
    CHECK(strict.out.find("F 0.900") != std::string::npos);
    CHECK(strict.out.find("below --min-f 0.95") != std::string::npos);
}

TEST_CASE("orrery-compare: a missing object fails --min-f, --json gives the figures") {
    const auto dir = scratch_dir("missing");
    const auto ours = save(dir, "ours.png", picture(0, false));
    const auto theirs = save(dir, "theirs.png", picture());
    const RunResult run = compare({ours.string(), theirs.string(), "--json", "--min-f", "0.9"});
    CHECK(run.status == 1);
    // precision 1, recall 100/200: F = 2/3.
    CHECK(run.out.find("\"f\": 0.6667, \"precision\": 1.0000, \"recall\": 0.5000") !=
          std::string::npos);
    CHECK(run.out.find("\"pass\": false") != std::string::npos);
}

TEST_CASE("orrery-compare: a colour change fails --max-colour, not --min-f") {
    const auto dir = scratch_dir("colour");
    const auto ours = save(dir, "ours.png", picture(0, true, {230, 170, 0, 255}));
    const auto theirs = save(dir, "theirs.png", picture());
    // 100 of 200 foreground pixels differ by 30 + 30 over 3 channels: mean 10.
    const RunResult run =
        compare({ours.string(), theirs.string(), "--min-f", "0.99", "--max-colour", "6"});
    CHECK(run.status == 1);
    CHECK(run.out.find("mean colour difference 10.0") != std::string::npos);
    CHECK(run.out.find("above --max-colour 6") != std::string::npos);
    CHECK(compare({ours.string(), theirs.string(), "--max-colour", "10"}).status == 0);
}

TEST_CASE("orrery-compare: --find-client finds the picture in a capture with a title bar") {
    const auto dir = scratch_dir("capture");
    const Image ours_image = picture();
    Image capture(66, 96);
    fill(capture, 0, 0, 66, 96, {47, 47, 47, 255});
    fill(capture, 1, 0, 64, 31, {255, 255, 255, 255});
    fill(capture, 8, 10, 30, 8, {0, 0, 0, 255});
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            capture.set(1 + x, 31 + y, ours_image.at(x, y));
        }
    }
    const auto ours = save(dir, "ours.png", ours_image);
    const auto theirs = save(dir, "capture.png", capture);
    const auto diff = dir / "diff.png";
    // Without --find-client the sizes do not match: bad input.
    const RunResult plain = compare({ours.string(), theirs.string()});
    CHECK(plain.status == 2);
    CHECK(plain.err.find("is 64x64 but") != std::string::npos);
    const RunResult run = compare({ours.string(), theirs.string(), "--find-client", "--diff",
                                   diff.string(), "--min-f", "1", "--max-colour", "0"});
    CHECK(run.status == 0);
    CHECK(run.out.find("client area at (1, 31), 64x64 compared") != std::string::npos);
    const auto panel = read_png(diff);
    REQUIRE(panel.has_value());
    CHECK(panel->width == 192);
    CHECK(panel->height == 64);
    CHECK(panel->at(64 + 6, 6) == Image::Pixel{200, 200, 0, 255});
    // --at gives the placement by hand.
    CHECK(compare({ours.string(), theirs.string(), "--at", "1", "31", "--min-f", "1"}).status == 0);
}

TEST_CASE("orrery-compare: bad input exits 2 with a message naming the file") {
    const auto dir = scratch_dir("bad");
    const auto good = save(dir, "good.png", picture());
    write_text(dir / "broken.png", "not a png");
    const RunResult broken = compare({good.string(), (dir / "broken.png").string()});
    CHECK(broken.status == 2);
    CHECK(broken.err.find("broken.png") != std::string::npos);
    const RunResult missing = compare({(dir / "nope.png").string(), good.string()});
    CHECK(missing.status == 2);
    CHECK(missing.err.find("nope.png") != std::string::npos);
    CHECK(compare({good.string(), good.string(), "--tolerance", "-1"}).status == 2);
    CHECK(compare({good.string(), good.string(), "--min-f", "2"}).status == 2);
    const auto diff = dir / "no-such-folder" / "diff.png";
    CHECK(compare({good.string(), good.string(), "--diff", diff.string()}).status == 2);
    CHECK_FALSE(std::filesystem::exists(diff));
}
