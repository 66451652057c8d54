// Conformance: every official course scene rendered by `engine --headless` and compared with the
// course's screenshot, in both looks. Metric and thresholds: docs/CONFORMANCE.md.
//
// Phases 1-3 are drawn --wireframe --axes (test_3_1 also --curves), phase 4 lit with --axes, as
// the screenshots show; phase 4 and 4_7 once in the modern look and once in the course look
// (--look course: the course's fixed-function lighting). The metric is the one of
// <orrery/stage/compare.hpp> (as orrery-compare): the window capture's client area is found by
// stage::find_client_area() (three screenshots are hand-cropped; where a crop cut the client area
// short, the missing rows are left out), then foreground masks (max channel > 40 of 255) are
// compared with a tolerance of 2 px:
//   precision = our foreground pixels within 2 px of a reference foreground pixel / ours
//   recall    = reference foreground pixels within 2 px of ours / theirs
//   F = 2 P R / (P + R)
// Phase 4 also bounds the mean colour difference over the reference foreground.
// Side-by-side images (ours | reference client area | difference x4) are written to
// build/<preset>/tests/apps/engine/engine_gl_tests-output/conformance/<scene>[.course].png.
// Skips, saying so, when the staged conformance data or the engine is absent.

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include <orrery/render/image.hpp>
#include <orrery/stage/compare.hpp>
#include <orrery/testing/png.hpp>
#include <orrery/testing/run.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::testing;
using orrery::render::Image;
namespace stage = orrery::stage;

namespace {

const std::filesystem::path staged = ORRERY_STAGED_CONFORMANCE_DIR;
const std::string engine = ORRERY_PROGRAM_ENGINE;

// The metric lives in <orrery/stage/compare.hpp> (orrery-compare uses the same functions).
struct Score {
    stage::Comparison c;
    stage::Placement at;
};

// The capture's client area found by the F-score, then measured there.
Score best_score(const Image& ours, const Image& reference, int radius) {
    const stage::CompareOptions options{.tolerance = radius};
    const auto at = stage::find_client_area(ours, reference, options);
    if (!at) {
        FAIL(at.error().message);
    }
    return {stage::compare_pictures(ours, reference, *at, options), *at};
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
                   const std::string& suffix = "", int size = 512) {
    const std::filesystem::path out = output_dir() / (xml + suffix + ".ours.png");
    std::filesystem::remove(out);
    const std::string command = "exec '" + engine + "' '" + (staged / phase / xml).string() +
                                "' --headless --size " + std::to_string(size) + "x" +
                                std::to_string(size) + " " + flags + " -o '" + out.string() + "'";
    const RunResult run = run_program({"/bin/sh", "-c", command});
    REQUIRE_MESSAGE(run.status == 0, "engine failed: " << command << "\n" << run.err);
    auto image = read_png(out);
    REQUIRE_MESSAGE(image.has_value(), "no picture from " << command);
    REQUIRE(image->width == size);
    REQUIRE(image->height == size);
    return std::move(image).value();
}

struct Case {
    const char* phase;
    const char* xml;
    const char* reference;
    const char* flags;
    double min_f;      ///< docs/CONFORMANCE.md
    double max_colour; ///< mean colour difference bound (phase 4); 255 = not checked
    int size = 512;    ///< the client area's side
};

void run_case(const Case& c) {
    std::string why;
    if (!available(why)) {
        MESSAGE("SKIPPED " << c.xml << ": " << why);
        return;
    }
    const std::string suffix =
        std::string(c.flags).find("--look course") != std::string::npos ? ".course" : "";
    const Image ours = render_scene(c.phase, c.xml, c.flags, suffix, c.size);
    const auto reference = read_png(staged / c.phase / c.reference);
    REQUIRE_MESSAGE(reference.has_value(), "cannot read " << c.reference);
    const Score s = best_score(ours, *reference, 2);
    (void)write_png(stage::difference_picture(ours, *reference, s.at),
                    output_dir() / (std::string(c.xml) + suffix + ".png"));
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << c.xml << suffix << ": F " << s.c.f
         << " (precision " << s.c.precision << ", recall " << s.c.recall
         << "), mean colour difference " << std::setprecision(1) << s.c.colour
         << ", client area at (" << s.at.x << ", " << s.at.y << ")";
    MESSAGE(line.str());
    CHECK(s.c.f >= c.min_f);
    CHECK(s.c.colour <= c.max_colour);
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

// The course look (--look course): F >= 0.97 and colour <= 6 for every phase-4 scene and 4_7, the
// issue's bounds. Drawn from phase4-course/ (cmake/OrreryConformance.cmake): the same scenes with
// the plane and the teapot made with the course's texture coordinates (`generator --uv course`,
// 4_7's plane `--uv course-2021`; docs/CONFORMANCE.md, note (e)). Measured: colour 0.0-0.6 for the
// untextured scenes, 2.3 (4_6) and 2.1 (4_7); what is left there is the aliasing of the teapot's
// unfiltered texture, which a sub-pixel difference moves.
#define COURSE_CASE(xml, reference, size, max_colour)                                              \
    TEST_CASE("conformance (course look): " xml) {                                                 \
        run_case(                                                                                  \
            {"phase4-course", xml, reference, "--look course --axes", 0.97, max_colour, size});    \
    }

COURSE_CASE("test_4_1.xml", "4_1.png", 512, 6.0)
COURSE_CASE("test_4_2.xml", "4_2.png", 512, 6.0)
COURSE_CASE("test_4_3.xml", "4_3.png", 512, 6.0)
COURSE_CASE("test_4_4.xml", "4_4.png", 512, 6.0)
COURSE_CASE("test_4_5.xml", "4_5.png", 512, 6.0)
COURSE_CASE("test_4_6.xml", "4_6.png", 512, 6.0)
// 4_7.png has no XML in this set: test_4_7.xml is test_4_6.xml at 800x800 with the finer cone
// and sphere MANIFEST.md names and the 2021/22 generator's plane (cmake/OrreryConformance.cmake).
COURSE_CASE("test_4_7.xml", "4_7.png", 800, 6.0)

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
        MESSAGE("t = " << time.str() << ": F " << s.c.f);
    }
}
