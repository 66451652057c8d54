#pragma once
// Golden-image checks. A picture passes when it is within the case's tolerances of the committed
// golden PNG; on failure NAME.actual.png and NAME.diff.png (x4) are written to the test's output
// folder. Re-bless after an intended change with ORRERY_BLESS=1 (writes the golden files), then
// look at the new images before committing them:
//   ORRERY_BLESS=1 ctest --preset dev -R golden

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <orrery/render/image.hpp>
#include <orrery/testing/image_compare.hpp>
#include <orrery/testing/png.hpp>

namespace orrery::testing {

/// What a golden comparison allows; each test says why its values.
struct GoldenTolerance {
    int max = 255;        ///< largest channel difference, 0..255
    double mean = 0.5;    ///< mean channel difference
    double over_16 = 0.0; ///< fraction of pixels with a channel differing by more than 16
};

/// Whether this run re-blesses golden images (ORRERY_BLESS=1).
inline bool blessing() {
    const char* bless = std::getenv("ORRERY_BLESS");
    return bless != nullptr && std::string(bless) == "1";
}

/// Compares `actual` with the PNG `golden` (or writes it when blessing); failures go to out_dir.
inline void check_golden(const render::Image& actual, const std::filesystem::path& golden,
                         const GoldenTolerance& tolerance, const std::filesystem::path& out_dir) {
    const std::string name = golden.stem().string();
    if (blessing()) {
        REQUIRE_MESSAGE(write_png(actual, golden), "cannot write " << golden.string());
        MESSAGE("blessed " << golden.string());
        return;
    }
    const auto expected = read_png(golden);
    REQUIRE_MESSAGE(expected.has_value(),
                    "missing golden " << golden.string() << " (bless with ORRERY_BLESS=1)");
    REQUIRE(expected->width == actual.width);
    REQUIRE(expected->height == actual.height);
    const ImageDiff diff = compare_images(actual, *expected);
    const bool pass = diff.max <= tolerance.max && diff.mean <= tolerance.mean &&
                      diff.over_16 <= tolerance.over_16;
    if (!pass) {
        std::filesystem::create_directories(out_dir);
        (void)write_png(actual, out_dir / (name + ".actual.png"));
        (void)write_png(diff.difference, out_dir / (name + ".diff.png"));
    }
    INFO(name << ": max " << diff.max << ", mean " << diff.mean << ", over 16: "
              << diff.over_16 * 100.0 << " % (images in " << out_dir.string() << ")");
    CHECK(pass);
}

} // namespace orrery::testing
