// The course generators' texture coordinates (course_uv.hpp): the plane's two mappings and the
// patches' flip, against the rule read off 4_6.png and 4_7.png (docs/CONFORMANCE.md, note (e)).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include <orrery/geometry/bezier.hpp>
#include <orrery/geometry/course_uv.hpp>
#include <orrery/geometry/primitives.hpp>

namespace geo = orrery::geometry;
using orrery::PreconditionError;

namespace {

// The cell (column, row) of a plane() triangle, from its corners' positions (not its uvs): rows
// counted from the +Z edge, columns from the -X edge, as plane()'s u and v run.
std::pair<int, int> cell_of(const geo::MeshData& m, std::size_t t, float length, int d) {
    glm::vec3 c(0.0F);
    for (int k = 0; k < 3; ++k) {
        c += m.positions[m.indices[t + static_cast<std::size_t>(k)]];
    }
    c /= 3.0F;
    const float step = length / static_cast<float>(d);
    return {static_cast<int>(std::floor((c.x + length / 2) / step)),
            static_cast<int>(std::floor((length / 2 - c.z) / step))};
}

} // namespace

TEST_CASE("course uv: the plane keeps its triangles, its cells get their own corners") {
    for (std::uint32_t d = 1; d <= 6; ++d) {
        for (const auto mapping : {geo::CourseUv::Course2023, geo::CourseUv::Course2021}) {
            CAPTURE(d);
            const geo::MeshData plane = geo::plane(2.0F, d);
            const geo::MeshData course = geo::course_plane_uvs(plane, d, mapping);
            CHECK(course.vertex_count() == 4 * d * d);
            REQUIRE(course.indices.size() == plane.indices.size());
            CHECK(geo::validate(course));
            for (std::size_t i = 0; i < plane.indices.size(); ++i) {
                CHECK(course.positions[course.indices[i]] == plane.positions[plane.indices[i]]);
                CHECK(course.normals[course.indices[i]] == plane.normals[plane.indices[i]]);
            }
        }
    }
}

TEST_CASE("course uv: 2022/23 plane, rows of cells show the bands in reverse order") {
    // plane()'s v = (L/2 - z) / L; row k (from the +Z edge) shows band d-1-k, upright:
    // v' = v + (d - 1 - 2k) / d; u as plane()'s.
    for (std::uint32_t d = 1; d <= 5; ++d) {
        const geo::MeshData plane = geo::plane(2.0F, d);
        const geo::MeshData course = geo::course_plane_uvs(plane, d, geo::CourseUv::Course2023);
        const auto n = static_cast<int>(d);
        for (std::size_t t = 0; t < course.indices.size(); t += 3) {
            const auto [column, row] = cell_of(course, t, 2.0F, n);
            for (std::size_t k = 0; k < 3; ++k) {
                const glm::vec2 ours = plane.uvs[plane.indices[t + k]];
                const glm::vec2 theirs = course.uvs[course.indices[t + k]];
                CHECK(theirs.x == ours.x);
                CHECK(theirs.y == doctest::Approx(ours.y + static_cast<float>(n - 1 - 2 * row) /
                                                               static_cast<float>(n)));
                CHECK(theirs.y >= static_cast<float>(n - 1 - row) / static_cast<float>(n) - 1e-6F);
                CHECK(theirs.y <= static_cast<float>(n - row) / static_cast<float>(n) + 1e-6F);
            }
            (void)column;
        }
    }
    // 4_6's plane (2 3): the corner at (-1, 0, 1) shows v = 2/3 (the top band), the far corner
    // (1, 0, -1) v = 1/3.
    const geo::MeshData course =
        geo::course_plane_uvs(geo::plane(2.0F, 3), 3, geo::CourseUv::Course2023);
    for (std::size_t i = 0; i < course.vertex_count(); ++i) {
        if (course.positions[i] == glm::vec3(-1, 0, 1)) {
            CHECK(course.uvs[i].y == doctest::Approx(2.0 / 3.0));
        }
        if (course.positions[i] == glm::vec3(1, 0, -1)) {
            CHECK(course.uvs[i].y == doctest::Approx(1.0 / 3.0));
        }
    }
}

TEST_CASE("course uv: 2021/22 plane, the whole texture in every cell") {
    for (std::uint32_t d = 1; d <= 5; ++d) {
        const geo::MeshData plane = geo::plane(2.0F, d);
        const geo::MeshData course = geo::course_plane_uvs(plane, d, geo::CourseUv::Course2021);
        const auto n = static_cast<float>(d);
        for (std::size_t t = 0; t < course.indices.size(); t += 3) {
            const auto [column, row] = cell_of(course, t, 2.0F, static_cast<int>(d));
            for (std::size_t k = 0; k < 3; ++k) {
                const glm::vec2 ours = plane.uvs[plane.indices[t + k]];
                const glm::vec2 theirs = course.uvs[course.indices[t + k]];
                CHECK(theirs.x == doctest::Approx(ours.x * n - static_cast<float>(column)));
                CHECK(theirs.y == doctest::Approx(ours.y * n - static_cast<float>(row)));
                CHECK((theirs.x > -1e-5F && theirs.x < 1 + 1e-5F));
                CHECK((theirs.y > -1e-5F && theirs.y < 1 + 1e-5F));
            }
        }
    }
}

TEST_CASE("course uv: patches run backwards in u and v, nothing else changes") {
    geo::PatchSet set;
    set.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0, 1, 0}, {1, 1, 1},
                  {2, 1, 1}, {3, 1, 0}, {0, 2, 0}, {1, 2, 1}, {2, 2, 1}, {3, 2, 0},
                  {0, 3, 0}, {1, 3, 0}, {2, 3, 0}, {3, 3, 0}};
    set.patches.push_back({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15});
    const geo::MeshData mesh = geo::tessellate(set, 4);
    const geo::MeshData course = geo::course_patch_uvs(mesh, geo::CourseUv::Course2023);
    REQUIRE(course.uvs.size() == mesh.uvs.size());
    for (std::size_t i = 0; i < mesh.uvs.size(); ++i) {
        CHECK(course.uvs[i] == glm::vec2(1.0F) - mesh.uvs[i]);
    }
    CHECK(course.positions == mesh.positions);
    CHECK(course.indices == mesh.indices);
    CHECK(geo::course_patch_uvs(mesh, geo::CourseUv::Course2021) == course);
    CHECK_THROWS_AS((void)geo::course_patch_uvs(geo::tessellate(set, 4, geo::Tangents::Yes),
                                                geo::CourseUv::Course2023),
                    PreconditionError);
}

TEST_CASE("course uv: a mesh that is not plane(length, d) is a precondition error") {
    const geo::MeshData plane = geo::plane(2.0F, 3);
    CHECK_THROWS_AS((void)geo::course_plane_uvs(plane, 2, geo::CourseUv::Course2023),
                    PreconditionError);
    CHECK_THROWS_AS((void)geo::course_plane_uvs(plane, 0, geo::CourseUv::Course2023),
                    PreconditionError);
    CHECK_THROWS_AS((void)geo::course_plane_uvs(geo::plane(2.0F, 3, geo::Tangents::Yes), 3,
                                                geo::CourseUv::Course2021),
                    PreconditionError);
}
