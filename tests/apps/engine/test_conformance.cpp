// Conformance: every official course scene rendered by `engine --headless` at 512x512 and
// compared with the course's screenshot. Metric and thresholds: docs/CONFORMANCE.md.
//
// Phases 1-3 are drawn --wireframe --axes (test_3_1 also --curves), phase 4 lit with --axes, as
// the screenshots show. The screenshot's 512x512 client area sits at (1, 31) in a 514x544 window
// capture; three are hand-cropped, so the offset is searched near there (the best offset is
// reported; where a crop cut the client area short, the missing rows are left out). Foreground
// masks (max channel > 40 of 255) of ours and theirs are compared with a tolerance of `radius`
// pixels (a 1-2 px line offset between rasterisers is not an error):
//   precision = our foreground pixels within `radius` of a reference foreground pixel / ours
//   recall    = reference foreground pixels within `radius` of ours / theirs
//   F = 2 P R / (P + R)
// Phase 4 also bounds the mean colour difference over the reference foreground.
// Side-by-side images (ours | reference client area | difference x4) are written to
// build/<preset>/tests/apps/engine/engine_conformance_tests-output/conformance/<scene>.png.
// Skips, saying so, when the staged conformance data or the engine is absent.

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include <orrery/render/image.hpp>
#include <orrery/testing/image_compare.hpp>
#include <orrery/testing/png.hpp>
#include <orrery/testing/run.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::testing;
using orrery::render::Image;

namespace {

const std::filesystem::path staged = ORRERY_STAGED_CONFORMANCE_DIR;
const std::string engine = ORRERY_PROGRAM_ENGINE;

struct Mask {
    int width = 0, height = 0;
    std::vector<std::uint8_t> bits;
    [[nodiscard]] bool at(int x, int y) const {
        return bits[static_cast<std::size_t>(y * width + x)] != 0;
    }
};

Mask foreground(const Image& image, int x0, int y0, int w, int h) {
    Mask mask{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h))};
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const Image::Pixel p = image.at(x0 + x, y0 + y);
            mask.bits[static_cast<std::size_t>(y * w + x)] = std::max({p.r, p.g, p.b}) > 40 ? 1 : 0;
        }
    }
    return mask;
}

// Square dilation by `radius` (separable: rows then columns).
Mask dilate(const Mask& in, int radius) {
    Mask rows = in;
    for (int y = 0; y < in.height; ++y) {
        for (int x = 0; x < in.width; ++x) {
            bool any = false;
            for (int d = -radius; d <= radius && !any; ++d) {
                const int xx = x + d;
                any = xx >= 0 && xx < in.width && in.at(xx, y);
            }
            rows.bits[static_cast<std::size_t>(y * in.width + x)] = any ? 1 : 0;
        }
    }
    Mask out = rows;
    for (int y = 0; y < in.height; ++y) {
        for (int x = 0; x < in.width; ++x) {
            bool any = false;
            for (int d = -radius; d <= radius && !any; ++d) {
                const int yy = y + d;
                any = yy >= 0 && yy < in.height && rows.at(x, yy);
            }
            out.bits[static_cast<std::size_t>(y * in.width + x)] = any ? 1 : 0;
        }
    }
    return out;
}

struct Score {
    double precision = 0, recall = 0, f = 0;
    double colour = 0; ///< mean |ours - theirs| per channel over the reference foreground
    int offset_x = 0, offset_y = 0;
};

// Our pixel (x, y) is compared with reference pixel (x + ox, y + oy); our pixels whose
// counterpart falls outside the (hand-cropped) screenshot are left out of every count.
Score score_at(const Image& ours, const Mask& our_mask, const Mask& our_dilated, const Mask& their,
               const Mask& their_dilated, const Image& reference, int ox, int oy) {
    long long ours_n = 0, ours_hit = 0, theirs_n = 0, theirs_hit = 0, colour_sum = 0;
    for (int y = std::max(0, -oy); y < std::min(512, reference.height - oy); ++y) {
        for (int x = std::max(0, -ox); x < std::min(512, reference.width - ox); ++x) {
            const bool theirs_here = their.at(x + ox, y + oy);
            if (our_mask.at(x, y)) {
                ++ours_n;
                ours_hit += their_dilated.at(x + ox, y + oy) ? 1 : 0;
            }
            if (theirs_here) {
                ++theirs_n;
                theirs_hit += our_dilated.at(x, y) ? 1 : 0;
                const Image::Pixel a = ours.at(x, y);
                const Image::Pixel b = reference.at(x + ox, y + oy);
                colour_sum += std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
            }
        }
    }
    Score s;
    s.precision = ours_n ? double(ours_hit) / double(ours_n) : 0.0;
    s.recall = theirs_n ? double(theirs_hit) / double(theirs_n) : 0.0;
    s.f = s.precision + s.recall > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0;
    s.colour = theirs_n ? double(colour_sum) / double(theirs_n * 3) : 255.0;
    s.offset_x = ox;
    s.offset_y = oy;
    return s;
}

// The best-scoring placement of the 512x512 client area: x in [-4, 4], y in [24, 38] around
// the nominal (1, 31) of an uncropped capture.
Score best_score(const Image& ours, const Image& reference, int radius) {
    const Mask our_mask = foreground(ours, 0, 0, 512, 512);
    const Mask our_dilated = dilate(our_mask, radius);
    const Mask their = foreground(reference, 0, 0, reference.width, reference.height);
    const Mask their_dilated = dilate(their, radius);
    Score best;
    best.f = -1;
    for (int oy = 24; oy <= 38; ++oy) {
        for (int ox = -4; ox <= 4; ++ox) {
            const Score s =
                score_at(ours, our_mask, our_dilated, their, their_dilated, reference, ox, oy);
            if (s.f > best.f) {
                best = s;
            }
        }
    }
    return best;
}

// The reference's client area at the chosen offset, black where the screenshot has no pixel.
Image client_area(const Image& reference, int ox, int oy) {
    Image out(512, 512);
    for (int y = 0; y < 512; ++y) {
        for (int x = 0; x < 512; ++x) {
            const int rx = x + ox, ry = y + oy;
            const bool inside = rx >= 0 && ry >= 0 && rx < reference.width && ry < reference.height;
            out.set(x, y, inside ? reference.at(rx, ry) : Image::Pixel{0, 0, 0, 255});
        }
    }
    return out;
}

bool available(std::string& why) {
    if (engine.empty()) {
        why = "the engine is not part of this build (it needs the scene and render libraries)";
        return false;
    }
    if (staged.empty() || !std::filesystem::is_directory(staged / "phase1")) {
        why = "no staged conformance data (ORRERY_CONFORMANCE_DIR absent or no generator)";
        return false;
    }
    return true;
}

std::filesystem::path output_dir() {
    const std::filesystem::path dir = std::filesystem::path(ORRERY_TEST_OUTPUT_DIR) / "conformance";
    std::filesystem::create_directories(dir);
    return dir;
}

// Renders `xml` with `flags`; returns the image (a failed run fails the test).
Image render_scene(const std::string& phase, const std::string& xml, const std::string& flags,
                   const std::string& suffix = "") {
    const std::filesystem::path out = output_dir() / (xml + suffix + ".ours.png");
    std::filesystem::remove(out);
    const std::string command = "exec '" + engine + "' '" + (staged / phase / xml).string() +
                                "' --headless --size 512x512 " + flags + " -o '" + out.string() +
                                "'";
    const RunResult run = run_program({"/bin/sh", "-c", command});
    REQUIRE_MESSAGE(run.status == 0, "engine failed: " << command << "\n" << run.err);
    auto image = read_png(out);
    REQUIRE_MESSAGE(image.has_value(), "no picture from " << command);
    REQUIRE(image->width == 512);
    REQUIRE(image->height == 512);
    return std::move(image).value();
}

struct Case {
    const char* phase;
    const char* xml;
    const char* reference;
    const char* flags;
    double min_f;      ///< docs/CONFORMANCE.md
    double max_colour; ///< mean colour difference bound (phase 4); 255 = not checked
};

void run_case(const Case& c) {
    std::string why;
    if (!available(why)) {
        MESSAGE("SKIPPED " << c.xml << ": " << why);
        return;
    }
    const Image ours = render_scene(c.phase, c.xml, c.flags);
    const auto reference = read_png(staged / c.phase / c.reference);
    REQUIRE_MESSAGE(reference.has_value(), "cannot read " << c.reference);
    const Score s = best_score(ours, *reference, 2);
    const Image client = client_area(*reference, s.offset_x, s.offset_y);
    Image diff = compare_images(ours, client).difference;
    (void)write_png(side_by_side({&ours, &client, &diff}),
                    output_dir() / (std::string(c.xml) + ".png"));
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << c.xml << ": F " << s.f << " (precision "
         << s.precision << ", recall " << s.recall << "), mean colour difference "
         << std::setprecision(1) << s.colour << ", client area at (" << s.offset_x << ", "
         << s.offset_y << ")";
    MESSAGE(line.str());
    CHECK(s.f >= c.min_f);
    CHECK(s.colour <= c.max_colour);
}

} // namespace

// Thresholds: a little below what the current renderer reaches (docs/CONFORMANCE.md gives the
// measured values), so a regression of a few percent of the picture fails.
#define CONFORMANCE_CASE(phase, xml, reference, flags, min_f, max_colour)                          \
    TEST_CASE("conformance: " xml) {                                                               \
        run_case({phase, xml, reference, flags, min_f, max_colour});                               \
    }

CONFORMANCE_CASE("phase1", "test_1_1.xml", "test_1_1.png", "--no-postfx --wireframe --axes", 0.97,
                 255)
CONFORMANCE_CASE("phase1", "test_1_2.xml", "test_1_2.png", "--no-postfx --wireframe --axes", 0.97,
                 255)
CONFORMANCE_CASE("phase1", "test_1_3.xml", "test_1_3.png", "--no-postfx --wireframe --axes", 0.97,
                 255)
CONFORMANCE_CASE("phase1", "test_1_4.xml", "test_1_4.png", "--no-postfx --wireframe --axes", 0.95,
                 255)
CONFORMANCE_CASE("phase1", "test_1_5.xml", "test_1_5.png", "--no-postfx --wireframe --axes", 0.97,
                 255)
CONFORMANCE_CASE("phase2", "test_2_1.xml", "test_2_1.png", "--no-postfx --wireframe --axes", 0.97,
                 255)
CONFORMANCE_CASE("phase2", "test_2_2.xml", "test_2_2.png", "--no-postfx --wireframe --axes", 0.97,
                 255)
CONFORMANCE_CASE("phase2", "test_2_3.xml", "test_2_3.png", "--no-postfx --wireframe --axes", 0.97,
                 255)
CONFORMANCE_CASE("phase2", "test_2_4.xml", "test_2_4.png", "--no-postfx --wireframe --axes", 0.97,
                 255)
CONFORMANCE_CASE("phase3", "test_3_1.xml", "test_3_1.png",
                 "--no-postfx --wireframe --axes --curves --time " ORRERY_TEST_3_1_TIME, 0.82, 255)
CONFORMANCE_CASE("phase3", "test_3_2.xml", "test_3_2.png", "--no-postfx --wireframe --axes", 0.95,
                 255)
CONFORMANCE_CASE("phase4", "test_4_1.xml", "4_1.png", "--no-postfx --axes", 0.97, 15)
CONFORMANCE_CASE("phase4", "test_4_2.xml", "4_2.png", "--no-postfx --axes", 0.97, 15)
CONFORMANCE_CASE("phase4", "test_4_3.xml", "4_3.png", "--no-postfx --axes", 0.97, 18)
CONFORMANCE_CASE("phase4", "test_4_4.xml", "4_4.png", "--no-postfx --axes", 0.94, 50)
CONFORMANCE_CASE("phase4", "test_4_5.xml", "4_5.png", "--axes", 0.89, 40)
CONFORMANCE_CASE("phase4", "test_4_6.xml", "4_6.png", "--no-postfx --axes", 0.97, 26)

// Not a check: ORRERY_CONFORMANCE_SEARCH=1 scans test_3_1 over one 30 s period (lcm of the 3 s
// rotation and the 10 s path) and prints the best-matching times (how ORRERY_TEST_3_1_TIME was
// chosen).
TEST_CASE("conformance: test_3_1 time search (ORRERY_CONFORMANCE_SEARCH=1)") {
    std::string why;
    const char* search = std::getenv("ORRERY_CONFORMANCE_SEARCH");
    if (search == nullptr || std::string(search) != "1" || !available(why)) {
        return;
    }
    const auto reference = read_png(staged / "phase3" / "test_3_1.png");
    REQUIRE(reference.has_value());
    const double step =
        std::getenv("ORRERY_SEARCH_STEP") ? std::atof(std::getenv("ORRERY_SEARCH_STEP")) : 0.1;
    const double from =
        std::getenv("ORRERY_SEARCH_FROM") ? std::atof(std::getenv("ORRERY_SEARCH_FROM")) : 0.0;
    const double to =
        std::getenv("ORRERY_SEARCH_TO") ? std::atof(std::getenv("ORRERY_SEARCH_TO")) : 30.0;
    for (double t = from; t < to; t += step) {
        std::ostringstream time;
        time << std::fixed << std::setprecision(3) << t;
        const Image ours =
            render_scene("phase3", "test_3_1.xml",
                         "--no-postfx --wireframe --axes --curves --time " + time.str(), ".search");
        const Score s = best_score(ours, *reference, 2);
        MESSAGE("t = " << time.str() << ": F " << s.f);
    }
}
