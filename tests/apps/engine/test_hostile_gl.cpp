// Hostile-input rows of issue 12 that render a frame first (label gl): see test_hostile.cpp.
#include "hostile_table.hpp"

#include <string>
#include <vector>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

#include <orrery/testing/files.hpp>

namespace {

namespace fs = std::filesystem;
namespace test = orrery::testing;
using orrery::hostile::Row;

} // namespace

TEST_CASE("engine --headless: hostile output paths (class 3, output safety)") {
    const fs::path dir = test::scratch_dir("hostile-gl");
    REQUIRE(orrery::geometry::write_model(orrery::geometry::box(1.0F, 1), dir / "box.3d").ok());
    test::write_text(dir / "good.xml",
                     test::scene_text("<models><model file=\"box.3d\"/></models>\n"));
    // 251 + ".png": 255 characters, NAME_MAX; a temporary name made by appending to it would be
    // too long, and the valid output refused.
    const std::string longest = std::string(251, 'n') + ".png";
    const std::vector<Row> rows = {
        {"an output name of NAME_MAX characters",
         {"@/good.xml", "--headless", "--size", "32x32", "-o", "@/" + longest},
         0,
         {},
         0},
    };
    for (const Row& row : rows) {
        orrery::hostile::run_row(ORRERY_PROGRAM_ENGINE, row, dir);
    }
    CHECK(fs::is_regular_file(dir / longest));
    CHECK(fs::file_size(dir / longest) > 0);
    // Nothing else: no temporary left behind.
    CHECK(orrery::hostile::listing(dir) == std::set<std::string>{"box.3d", "good.xml", longest});
}
