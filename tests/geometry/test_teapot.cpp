// The repository's Utah teapot (data/teapot.patch, written from Newell's public-domain table) is
// the same surface as the course's teapot.patch: checked number by number when the course's
// reference data is present, skipped with a message otherwise.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include <glm/common.hpp>

#include <orrery/geometry/bezier.hpp>

#include "scratch_files.hpp"

namespace geo = orrery::geometry;
namespace fs = std::filesystem;

namespace {

const fs::path ours = fs::path(ORRERY_SOURCE_DIR) / "data" / "teapot.patch";
const fs::path course = fs::path(ORRERY_CONFORMANCE_DIR) / "patches" / "teapot.patch";

} // namespace

TEST_CASE("data/teapot.patch: Newell's table, 32 patches over 306 points inside the known bounds") {
    const auto set = geo::read_patches(ours);
    REQUIRE_MESSAGE(set.ok(), (set.ok() ? "" : set.error().describe()));
    CHECK(set->patches.size() == 32);
    CHECK(set->points.size() == 306);
    glm::vec3 lo(1e9f);
    glm::vec3 hi(-1e9f);
    for (const glm::vec3& p : set->points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    // Spout tip x = 3.525, handle x = -3, body radius 2, bottom z = 0, lid knob z = 3.15.
    CHECK(lo == glm::vec3(-3.0f, -2.0f, 0.0f));
    CHECK(hi == glm::vec3(3.525f, 2.0f, 3.15f));
}

TEST_CASE("data/teapot.patch holds the course's teapot, control point for control point") {
    if (!fs::exists(course)) {
        MESSAGE("SKIPPED: " << course.string()
                            << " not found (the course's reference data, ORRERY_CONFORMANCE_DIR)");
        return;
    }
    const auto mine = geo::read_patches(ours);
    const auto theirs = geo::read_patches(course);
    REQUIRE(mine.ok());
    REQUIRE_MESSAGE(theirs.ok(), (theirs.ok() ? "" : theirs.error().describe()));
    // Numbered differently (306 points against the course's 290), not a copy of its bytes...
    CHECK(orrery::test::slurp(ours) != orrery::test::slurp(course));
    CHECK(mine->points.size() != theirs->points.size());
    // ...but every patch has the same 16 control points, bit for bit.
    REQUIRE(mine->patches.size() == theirs->patches.size());
    for (std::size_t k = 0; k < mine->patches.size(); ++k) {
        for (std::size_t c = 0; c < 16; ++c) {
            INFO("patch " << k << ", control point " << c);
            CHECK(mine->points[mine->patches[k][c]] == theirs->points[theirs->patches[k][c]]);
        }
    }
    // So the tessellations (what the demo and the course scenes draw) are identical.
    CHECK(geo::tessellate(*mine, 10) == geo::tessellate(*theirs, 10));
}
