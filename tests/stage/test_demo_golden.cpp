// The demo scene (build/<preset>/scenes/solar_system_procedural.xml: the procedural textures, so
// the picture does not depend on whether stellarium-data is installed) rendered offscreen under
// OSMesa at t = 10 s, 384 x 216, against tests/stage/golden/demo_t10.png (plain sRGB output) and
// demo_t10_postfx.png (postfx's default bloom and tone mapping). Each passes when
//   mean channel difference <= 1.0 (of 255) and at most 1 % of the pixels differ by more than 16.
// Why these and no max: on one Mesa version llvmpipe is deterministic and the difference is 0.
// Across versions, edges and highlights move by a few levels, and the 5 000 asteroids are a few
// pixels each, so a one-pixel shift of a rock changes single pixels completely: a max would
// fail on that, while a wrong orbit, scale, material or texture changes far more than 1 % of
// the picture (the sun alone covers about 2 %, each large planet 0.5-1 %).
// On failure NAME.actual.png and NAME.diff.png (x4) are written to
// build/<preset>/tests/stage/stage_gl_tests-output/golden/.
// Re-bless after an intended change to the scene, its tools or the renderer:
//   ORRERY_BLESS=1 ctest --preset dev -R demo_golden   (writes tests/stage/golden/demo_t10*.png)
// and look at the new image before committing it.

#include <doctest/doctest.h>

#include <filesystem>
#include <optional>
#include <string>

#include <orrery/render/headless_context.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>
#include <orrery/testing/golden.hpp>

namespace fs = std::filesystem;

namespace {

constexpr int width = 384;
constexpr int height = 216;

void check_demo_golden(const std::string& name,
                       const std::optional<orrery::postfx::Settings>& post) {
    if (std::string(ORRERY_DEMO_DIR).empty()) {
        MESSAGE("skipped: this build has no demo scene (it needs the generator and "
                "orrery-demo-assets)");
        return;
    }
    auto context = orrery::render::HeadlessContext::create(width, height);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    const fs::path scene = fs::path(ORRERY_DEMO_DIR) / "solar_system_procedural.xml";
    auto loaded = orrery::stage::load_scene(scene);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error().describe());
    // The belt really is 5 000 rocks on one mesh, so the renderer instances them.
    std::size_t rocks = 0;
    for (const auto& instance : loaded->scene.instances) {
        rocks += loaded->scene.models[instance.model].file == "asteroid.3d" ? 1U : 0U;
    }
    CHECK(rocks == 5000);

    const auto actual =
        orrery::stage::render_offscreen(*loaded, {.time = 10.0, .post = post}, width, height);
    REQUIRE_MESSAGE(actual.ok(), actual.error().describe());
    orrery::testing::check_golden(
        *actual, fs::path(ORRERY_SOURCE_DIR) / "tests/stage/golden" / (name + ".png"),
        {.max = 255, .mean = 1.0, .over_16 = 0.01}, fs::path(ORRERY_TEST_OUTPUT_DIR) / "golden");
}

} // namespace

TEST_CASE("demo_golden: the solar system at t = 10 s, plain sRGB output") {
    check_demo_golden("demo_t10", std::nullopt);
}

TEST_CASE("demo_golden: the solar system at t = 10 s through postfx's defaults (the sun blooms)") {
    check_demo_golden("demo_t10_postfx", orrery::postfx::Settings{});
}
