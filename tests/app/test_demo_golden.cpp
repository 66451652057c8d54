// The demo scene (build/<preset>/scenes/solar_system_procedural.xml: the procedural textures, so
// the picture does not depend on whether stellarium-data is installed) rendered offscreen under
// OSMesa at t = 10 s, 384 x 216, against tests/app/golden/demo_t10.png (plain sRGB output) and
// demo_t10_postfx.png (postfx's default bloom and tone mapping, when built). Each passes when
//   mean channel difference <= 1.0 (of 255) and at most 1 % of the pixels differ by more than 16.
// Why these and no max: on one Mesa version llvmpipe is deterministic and the difference is 0.
// Across versions, edges and highlights move by a few levels, and the 5 000 asteroids are a few
// pixels each, so a one-pixel shift of a rock changes single pixels completely: a max would
// fail on that, while a wrong orbit, scale, material or texture changes far more than 1 % of
// the picture (the sun alone covers about 2 %, each large planet 0.5-1 %).
// On failure NAME.actual.png and NAME.diff.png (x4) are written to
// build/<preset>/tests/app/app_gl_tests-output/.
// Re-bless after an intended change to the scene, its tools or the renderer:
//   ORRERY_BLESS=1 ctest --preset dev -R demo_golden     (writes tests/app/golden/demo_t10*.png)
// and look at the new image before committing it.

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <orrery/render/headless_context.hpp>
#include <orrery/render/image.hpp>

#include "image_check.hpp"
#include "scene_bridge.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int width = 384;
constexpr int height = 216;

void check_demo_golden(const std::string& name, const orrery::engine::PostProcessing* post) {
    auto context = orrery::render::HeadlessContext::create(width, height);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    const fs::path scene = fs::path(ORRERY_DEMO_DIR) / "solar_system_procedural.xml";
    auto loaded = orrery::engine::load_scene_and_models(scene);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    // The belt really is 5 000 rocks on one mesh, so the renderer instances them.
    std::size_t rocks = 0;
    for (const auto& instance : loaded->scene.instances) {
        rocks += loaded->scene.models[instance.model].file == "asteroid.3d" ? 1U : 0U;
    }
    CHECK(rocks == 5000);

    const auto actual = orrery::engine::render_offscreen(*loaded, 10.0, width, height, post);
    REQUIRE_MESSAGE(actual.ok(), actual.error().describe());

    const fs::path golden = fs::path(ORRERY_SOURCE_DIR) / "tests/app/golden" / (name + ".png");
    const fs::path out = ORRERY_TEST_OUTPUT_DIR;
    const char* bless = std::getenv("ORRERY_BLESS");
    if (bless != nullptr && std::string(bless) == "1") {
        const auto written = orrery::render::write_png(*actual, golden);
        REQUIRE_MESSAGE(written.ok(), written.error().describe());
        MESSAGE("blessed " << golden.string());
        return;
    }
    const auto expected = orrery::render::read_image(golden);
    REQUIRE_MESSAGE(expected.ok(), "missing golden " << golden.string()
                                                     << " (bless with ORRERY_BLESS=1): "
                                                     << expected.error().describe());
    REQUIRE(expected->width == width);
    REQUIRE(expected->height == height);
    const auto diff = orrery::app_testing::compare_images(*actual, *expected);
    const bool pass = diff.mean <= 1.0 && diff.over_16 <= 0.01;
    if (!pass) {
        (void)orrery::render::write_png(*actual, out / (name + ".actual.png"));
        (void)orrery::render::write_png(diff.difference, out / (name + ".diff.png"));
    }
    INFO(name << ": max " << diff.max << ", mean " << diff.mean
              << ", over 16: " << diff.over_16 * 100.0 << " % (images in " << out.string() << ")");
    CHECK(pass);
}

} // namespace

TEST_CASE("demo_golden: the solar system at t = 10 s, plain sRGB output") {
    check_demo_golden("demo_t10", nullptr);
}

#if ORRERY_ENGINE_POSTFX
TEST_CASE("demo_golden: the solar system at t = 10 s through postfx's defaults (the sun blooms)") {
    const orrery::engine::PostProcessing defaults{};
    check_demo_golden("demo_t10_postfx", &defaults);
}
#endif
