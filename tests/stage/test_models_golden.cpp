// Your own models next to the course's primitives (tests/data/models/models_scene.xml: an OBJ
// with its MTL and a map_Kd texture, a .glb with its node hierarchy and an embedded texture, the
// generator's sphere and box), rendered offscreen under OSMesa at 384 x 216 with the plain sRGB
// output, against tests/stage/golden/models_scene.png (also the README's picture,
// docs/images/your-own-models.png). Passes when the mean channel difference <= 1.0 (of 255) and
// at most 1 % of the pixels differ by more than 16; no max. Why: llvmpipe is deterministic on one
// Mesa version (difference 0); across versions edges and the roof's highlight move by a pixel,
// which changes single pixels completely, while a lost material, texture, part or node transform
// changes far more than 1 % (the tile alone covers about 3 % of the picture, each wall 2-4 %).
// On failure models_scene.actual.png and .diff.png go to
// build/<preset>/tests/stage/stage_gl_tests-output/golden/. Re-bless after an intended change:
//   ORRERY_BLESS=1 ctest --preset dev -R models_golden   (writes
//   tests/stage/golden/models_scene.png)
// and look at the picture before committing it (and copy it to docs/images/your-own-models.png).

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include <orrery/render/headless_context.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/offscreen.hpp>
#include <orrery/testing/golden.hpp>

namespace fs = std::filesystem;

TEST_CASE("models_golden: an OBJ + MTL with a texture and a textured .glb beside primitives") {
    if (std::string(ORRERY_MODELS_SCENE).empty()) {
        MESSAGE("skipped: this build has no models scene (it needs the generator)");
        return;
    }
    auto context = orrery::render::HeadlessContext::create(384, 216);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    const orrery::stage::LoadReport report = orrery::stage::load_scene_report(ORRERY_MODELS_SCENE);
    REQUIRE_MESSAGE(report.ok(), report.errors.front().describe());
    CHECK(report.warnings.empty());
    const orrery::stage::LoadedScene& loaded = *report.scene;
    // house.obj: two materials, two parts; tile.glb one; bricks.png and the tile's embedded
    // checker are the scene's two textures.
    REQUIRE(loaded.scene.models.size() == 4);
    CHECK(loaded.meshes.size() == 5);
    CHECK(loaded.scene.textures.size() == 2);
    const auto actual = orrery::stage::render_offscreen(loaded, {.post = std::nullopt}, 384, 216);
    REQUIRE_MESSAGE(actual.ok(), actual.error().describe());
    orrery::testing::check_golden(
        *actual, fs::path(ORRERY_SOURCE_DIR) / "tests/stage/golden/models_scene.png",
        {.max = 255, .mean = 1.0, .over_16 = 0.01}, fs::path(ORRERY_TEST_OUTPUT_DIR) / "golden");
}
