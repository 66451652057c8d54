// Primitives: exact smallest cases, then properties over a grid of parameters.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include <orrery/geometry/primitives.hpp>

#include "mesh_checks.hpp"

namespace geo = orrery::geometry;
using orrery::PreconditionError;
using namespace orrery::test;

namespace {

constexpr double pi = std::numbers::pi;

void check_vertex(const geo::MeshData& m, std::size_t i, glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
    INFO("vertex " << i);
    for (int c = 0; c < 3; ++c) {
        CHECK(m.positions[i][c] == doctest::Approx(p[c]).epsilon(1e-6));
        CHECK(m.normals[i][c] == doctest::Approx(n[c]).epsilon(1e-6));
    }
    CHECK(m.uvs[i].x == doctest::Approx(uv.x).epsilon(1e-6));
    CHECK(m.uvs[i].y == doctest::Approx(uv.y).epsilon(1e-6));
}

// All the properties every primitive has, plus the closed-solid ones when `closed`.
void check_properties(const geo::MeshData& m, bool closed, long euler_expected) {
    CHECK_MESSAGE(check_attributes(m).empty(), check_attributes(m));
    CHECK_MESSAGE(check_winding(m).empty(), check_winding(m));
    if (closed) {
        long euler = 0;
        const std::string closed_error = check_closed(m, euler);
        CHECK_MESSAGE(closed_error.empty(), closed_error);
        if (closed_error.empty()) {
            CHECK(euler == euler_expected);
        }
        CHECK(signed_volume(m) > 0.0);
    }
}

double rho(const glm::dvec3& p) {
    return std::hypot(p.x, p.z);
}

} // namespace

TEST_CASE("plane(2, 1) is exactly the expected quad") {
    const geo::MeshData m = geo::plane(2.0f, 1);
    REQUIRE(m.vertex_count() == 4);
    const glm::vec3 up(0, 1, 0);
    // Row j = 0 is v = 0, the +Z edge (the image is upright seen from above with -Z up).
    CHECK(m.positions == std::vector<glm::vec3>{{-1, 0, 1}, {1, 0, 1}, {-1, 0, -1}, {1, 0, -1}});
    CHECK(m.normals == std::vector<glm::vec3>(4, up));
    CHECK(m.uvs == std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}, {1, 1}});
    // Split along the (1,0)-(0,1) diagonal, (1,0,1)-(-1,0,-1), as in the course's screenshots.
    CHECK(m.indices == std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2});
    CHECK(m.tangents.empty());
}

TEST_CASE("box(2, 1) is exactly the expected 6 faces") {
    const geo::MeshData m = geo::box(2.0f, 1);
    REQUIRE(m.vertex_count() == 24);
    // Per face: normal, +u axis, +v axis (upright texture, u x v = n).
    const glm::vec3 faces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    std::vector<std::uint32_t> indices;
    for (std::uint32_t f = 0; f < 6; ++f) {
        const auto& [n, u, v] = faces[f];
        for (int j = 0; j < 2; ++j) {
            for (int i = 0; i < 2; ++i) {
                const std::size_t k =
                    4 * f + 2 * static_cast<std::size_t>(j) + static_cast<std::size_t>(i);
                INFO("face " << f << " corner " << i << "," << j);
                CHECK(m.positions[k] ==
                      n + static_cast<float>(2 * i - 1) * u + static_cast<float>(2 * j - 1) * v);
                CHECK(m.normals[k] == n);
                CHECK(m.uvs[k] == glm::vec2(static_cast<float>(i), static_cast<float>(j)));
            }
        }
        // Every diagonal runs along the sum of the face's world axes, (0,1,1), (1,0,1) or
        // (1,1,0): corners (1,0)-(0,1) on +X, +Y, -Z and (0,0)-(1,1) on -X, -Y, +Z.
        const bool rising = f == 1 || f == 3 || f == 4;
        constexpr std::uint32_t rising_quad[6] = {0, 1, 3, 0, 3, 2};
        constexpr std::uint32_t falling_quad[6] = {0, 1, 2, 1, 3, 2};
        for (std::uint32_t x : rising ? rising_quad : falling_quad) {
            indices.push_back(4 * f + x);
        }
    }
    CHECK(m.indices == indices);
}

TEST_CASE("sphere(1, 3, 2) is exactly the expected double pyramid") {
    const geo::MeshData m = geo::sphere(1.0f, 3, 2);
    REQUIRE(m.vertex_count() == 10);
    const float s = 0.8660254037844386f;
    for (std::size_t i = 0; i < 3; ++i) {
        const float u = (static_cast<float>(i) + 0.5f) / 3.0f;
        check_vertex(m, i, {0, -1, 0}, {0, -1, 0}, {u, 0});
        check_vertex(m, 7 + i, {0, 1, 0}, {0, 1, 0}, {u, 1});
    }
    check_vertex(m, 3, {0, 0, 1}, {0, 0, 1}, {0, 0.5f});
    check_vertex(m, 4, {s, 0, -0.5f}, {s, 0, -0.5f}, {1 / 3.0f, 0.5f});
    check_vertex(m, 5, {-s, 0, -0.5f}, {-s, 0, -0.5f}, {2 / 3.0f, 0.5f});
    check_vertex(m, 6, {0, 0, 1}, {0, 0, 1}, {1, 0.5f});
    CHECK(m.positions[6] == m.positions[3]); // the seam is bit-identical
    CHECK(m.indices ==
          std::vector<std::uint32_t>{0, 4, 3, 1, 5, 4, 2, 6, 5, 3, 4, 7, 4, 5, 8, 5, 6, 9});
}

TEST_CASE("cone(1, 2, 3, 1) is exactly the expected pyramid") {
    const geo::MeshData m = geo::cone(1.0f, 2.0f, 3, 1);
    REQUIRE(m.vertex_count() == 11);
    const float s = 0.8660254037844386f;
    const float k = 1.0f / std::sqrt(5.0f); // slant normal (2 sin, 1, 2 cos) / sqrt(5)
    check_vertex(m, 0, {0, 0, 1}, {0, k, 2 * k}, {0, 0});
    check_vertex(m, 1, {s, 0, -0.5f}, {2 * s * k, k, -k}, {1 / 3.0f, 0});
    check_vertex(m, 2, {-s, 0, -0.5f}, {-2 * s * k, k, -k}, {2 / 3.0f, 0});
    check_vertex(m, 3, {0, 0, 1}, {0, k, 2 * k}, {1, 0});
    // Apex: one vertex per slice with the slice's mid theta (60, 180, 300 degrees) and mid u.
    check_vertex(m, 4, {0, 2, 0}, {2 * s * k, k, k}, {1 / 6.0f, 1});
    check_vertex(m, 5, {0, 2, 0}, {0, k, -2 * k}, {0.5f, 1});
    check_vertex(m, 6, {0, 2, 0}, {-2 * s * k, k, k}, {5 / 6.0f, 1});
    // Base: centre then rim, facing -Y, planar UV upright from below.
    check_vertex(m, 7, {0, 0, 0}, {0, -1, 0}, {0.5f, 0.5f});
    check_vertex(m, 8, {0, 0, 1}, {0, -1, 0}, {0.5f, 1});
    check_vertex(m, 9, {s, 0, -0.5f}, {0, -1, 0}, {0.5f + 0.5f * s, 0.25f});
    check_vertex(m, 10, {-s, 0, -0.5f}, {0, -1, 0}, {0.5f - 0.5f * s, 0.25f});
    CHECK(m.indices ==
          std::vector<std::uint32_t>{0, 1, 4, 1, 2, 5, 2, 3, 6, 7, 9, 8, 7, 10, 9, 7, 8, 10});
}

TEST_CASE("cylinder(1, 1, 3, 1) and torus(1, 3, 3, 3) have exactly the expected layout") {
    const geo::MeshData c = geo::cylinder(1.0f, 1.0f, 3, 1);
    REQUIRE(c.vertex_count() == 16);
    CHECK(c.indices == std::vector<std::uint32_t>{0, 1, 4,  1,  5,  4,  1,  2,  5,  2,  6,  5,
                                                  2, 3, 6,  3,  7,  6,  8,  10, 9,  8,  11, 10,
                                                  8, 9, 11, 12, 13, 14, 12, 14, 15, 12, 15, 13});
    check_vertex(c, 0, {0, 0, 1}, {0, 0, 1}, {0, 0});
    check_vertex(c, 7, {0, 1, 1}, {0, 0, 1}, {1, 1});
    check_vertex(c, 8, {0, 0, 0}, {0, -1, 0}, {0.5f, 0.5f});
    check_vertex(c, 12, {0, 1, 0}, {0, 1, 0}, {0.5f, 0.5f});
    check_vertex(c, 13, {0, 1, 1}, {0, 1, 0}, {0.5f, 0}); // top: v runs along -Z

    const geo::MeshData t = geo::torus(1.0f, 3.0f, 3, 3); // tube radius 1 around radius 2
    REQUIRE(t.vertex_count() == 16);
    check_vertex(t, 0, {0, 0, 3}, {0, 0, 1}, {0, 0});
    check_vertex(t, 3, {0, 0, 3}, {0, 0, 1}, {1, 0});
    const float s = 0.8660254037844386f;
    // j = 1: phi = 120 degrees: ring radius 2 - 0.5, height sin(120).
    check_vertex(t, 4, {0, s, 1.5f}, {0, s, -0.5f}, {0, 1 / 3.0f});
    check_vertex(t, 12, {0, 0, 3}, {0, 0, 1}, {0, 1});
    CHECK(std::vector<std::uint32_t>(t.indices.begin(), t.indices.begin() + 6) ==
          std::vector<std::uint32_t>{0, 1, 4, 1, 5, 4});
    CHECK(t.indices.size() == 54);
}

TEST_CASE("sphere, cone, plane grid cells split along the (i+1, j)-(i, j+1) diagonal") {
    // sphere(1, 3, 3): south pole 0..2, rings at 3..6 and 7..10; its first grid cell follows the
    // 3 south-cap triangles.
    const geo::MeshData sp = geo::sphere(1.0f, 3, 3);
    REQUIRE(sp.indices.size() >= 15);
    CHECK(std::vector<std::uint32_t>(sp.indices.begin() + 9, sp.indices.begin() + 15) ==
          std::vector<std::uint32_t>{3, 4, 7, 4, 8, 7});
    // cone(1, 2, 3, 2): rings at 0..3 and 4..7; the side grid comes first.
    const geo::MeshData co = geo::cone(1.0f, 2.0f, 3, 2);
    REQUIRE(co.indices.size() >= 6);
    CHECK(std::vector<std::uint32_t>(co.indices.begin(), co.indices.begin() + 6) ==
          std::vector<std::uint32_t>{0, 1, 4, 1, 5, 4});
    // plane(2, 2): the centre is vertex 4; cell (1, 1) is 4 5 7 8, split 5-7.
    const geo::MeshData pl = geo::plane(2.0f, 2);
    REQUIRE(pl.indices.size() == 24);
    CHECK(std::vector<std::uint32_t>(pl.indices.begin() + 18, pl.indices.end()) ==
          std::vector<std::uint32_t>{4, 5, 7, 5, 8, 7});
}

TEST_CASE("counts equal the documented formulas") {
    for (std::uint32_t d : {1u, 2u, 3u, 8u}) {
        CHECK(geo::plane(1.0f, d).vertex_count() == (d + 1) * (d + 1));
        CHECK(geo::plane(1.0f, d).indices.size() == 6 * d * d);
        CHECK(geo::box(1.0f, d).vertex_count() == 6 * (d + 1) * (d + 1));
        CHECK(geo::box(1.0f, d).indices.size() == 36 * d * d);
        CHECK(geo::plane_sizes(d) == geo::MeshSizes{(d + 1) * (d + 1), 6 * d * d});
        CHECK(geo::box_sizes(d) == geo::MeshSizes{6 * (d + 1) * (d + 1), 36 * d * d});
    }
    for (std::uint32_t s : {3u, 4u, 7u, 16u}) {
        for (std::uint32_t t : {1u, 2u, 3u, 9u}) {
            INFO("slices " << s << " stacks " << t);
            if (t >= 2) {
                const auto m = geo::sphere(1.0f, s, t);
                CHECK(m.vertex_count() == 2 * s + (t - 1) * (s + 1));
                CHECK(m.indices.size() == 6 * s * (t - 1));
                CHECK(geo::sphere_sizes(s, t) ==
                      geo::MeshSizes{m.vertex_count(), m.indices.size()});
            }
            const auto cone = geo::cone(1.0f, 1.0f, s, t);
            CHECK(cone.vertex_count() == t * (s + 1) + 2 * s + 1);
            CHECK(cone.indices.size() == 6 * s * t);
            CHECK(geo::cone_sizes(s, t) ==
                  geo::MeshSizes{cone.vertex_count(), cone.indices.size()});
            const auto cyl = geo::cylinder(1.0f, 1.0f, s, t);
            CHECK(cyl.vertex_count() == (t + 1) * (s + 1) + 2 * (s + 1));
            CHECK(cyl.indices.size() == 6 * s * t + 6 * s);
            CHECK(geo::cylinder_sizes(s, t) ==
                  geo::MeshSizes{cyl.vertex_count(), cyl.indices.size()});
            if (t >= 3) {
                const auto tor = geo::torus(1.0f, 2.0f, s, t);
                CHECK(tor.vertex_count() == (s + 1) * (t + 1));
                CHECK(tor.indices.size() == 6 * s * t);
                CHECK(geo::torus_sizes(s, t) ==
                      geo::MeshSizes{tor.vertex_count(), tor.indices.size()});
            }
        }
    }
}

TEST_CASE("plane and box: attributes, winding, surface, closed, area and volume") {
    for (float length : {0.5f, 2.0f, 7.0f}) {
        for (std::uint32_t d : {1u, 2u, 3u, 5u}) {
            INFO("length " << length << " divisions " << d);
            const double h = 0.5 * length;
            const auto p = geo::plane(length, d);
            check_properties(p, false, 0);
            CHECK(check_on_surface(
                      p,
                      [h](const glm::dvec3& q) {
                          return std::max(std::abs(q.y),
                                          std::max(std::abs(q.x), std::abs(q.z)) > h + 1e-6 ? 1.0
                                                                                            : 0.0);
                      },
                      1e-7)
                      .empty());
            CHECK(surface_area(p) == doctest::Approx(double(length) * length).epsilon(1e-6));
            const auto b = geo::box(length, d);
            check_properties(b, true, 2);
            CHECK(check_on_surface(
                      b,
                      [h](const glm::dvec3& q) {
                          return std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)}) - h;
                      },
                      1e-6)
                      .empty());
            CHECK(surface_area(b) == doctest::Approx(6.0 * length * length).epsilon(1e-6));
            CHECK(signed_volume(b) ==
                  doctest::Approx(double(length) * length * length).epsilon(1e-5));
        }
    }
}

TEST_CASE("sphere, cone, cylinder, torus: attributes, winding, surface, closed solids") {
    for (std::uint32_t s : {3u, 4u, 7u, 16u}) {
        for (std::uint32_t t : {1u, 2u, 3u, 8u}) {
            INFO("slices " << s << " stacks " << t);
            if (t >= 2) {
                const float r = 1.5f;
                const auto m = geo::sphere(r, s, t);
                check_properties(m, true, 2);
                CHECK(check_on_surface(
                          m, [r](const glm::dvec3& q) { return glm::length(q) - r; }, 1e-6)
                          .empty());
                for (std::size_t i = 0; i < m.vertex_count(); ++i) {
                    REQUIRE(glm::length(m.normals[i] - m.positions[i] / r) < 1e-6f);
                }
            }
            {
                const double r = 0.75, h = 2.0;
                const auto m = geo::cone(float(r), float(h), s, t);
                check_properties(m, true, 2);
                CHECK(check_on_surface(
                          m,
                          [r, h](const glm::dvec3& q) {
                              const double base = std::abs(q.y) + std::max(0.0, rho(q) - r);
                              const double side = std::abs(rho(q) - r * (1.0 - q.y / h)) +
                                                  std::max(0.0, -q.y) + std::max(0.0, q.y - h);
                              return std::min(base, side);
                          },
                          1e-6)
                          .empty());
            }
            {
                const double r = 1.25, h = 0.5;
                const auto m = geo::cylinder(float(r), float(h), s, t);
                check_properties(m, true, 2);
                CHECK(check_on_surface(
                          m,
                          [r, h](const glm::dvec3& q) {
                              const double cap = std::min(std::abs(q.y), std::abs(q.y - h)) +
                                                 std::max(0.0, rho(q) - r);
                              const double side = std::abs(rho(q) - r) + std::max(0.0, -q.y) +
                                                  std::max(0.0, q.y - h);
                              return std::min(cap, side);
                          },
                          1e-6)
                          .empty());
            }
            if (t >= 3) {
                const double inner = 0.5, outer = 2.0;
                const double a = (outer - inner) / 2, centre = inner + a;
                const auto m = geo::torus(float(inner), float(outer), s, t);
                check_properties(m, true, 0);
                CHECK(check_on_surface(
                          m,
                          [a, centre](const glm::dvec3& q) {
                              return std::hypot(rho(q) - centre, q.y) - a;
                          },
                          1e-6)
                          .empty());
            }
        }
    }
}

TEST_CASE("area and volume converge to the analytic values") {
    struct Case {
        const char* name;
        std::function<geo::MeshData(std::uint32_t)> make;
        double area;
        double volume;
    };
    const double r = 1.0, h = 2.0, inner = 1.0, outer = 3.0, a = 1.0, centre = 2.0;
    const std::vector<Case> cases = {
        {"sphere", [](std::uint32_t n) { return geo::sphere(1.0f, 2 * n, n); }, 4 * pi * r * r,
         4.0 / 3.0 * pi * r * r * r},
        {"cone", [](std::uint32_t n) { return geo::cone(1.0f, 2.0f, n, n); },
         pi * r * r + pi * r * std::hypot(r, h), pi * r * r * h / 3},
        {"cylinder", [](std::uint32_t n) { return geo::cylinder(1.0f, 2.0f, n, 2); },
         2 * pi * r * r + 2 * pi * r * h, pi * r * r * h},
        {"torus", [](std::uint32_t n) { return geo::torus(1.0f, 3.0f, 2 * n, n); },
         4 * pi * pi * centre * a, 2 * pi * pi * centre * a * a},
    };
    (void)inner;
    (void)outer;
    for (const Case& c : cases) {
        INFO(c.name);
        double previous_area = 1e9, previous_volume = 1e9;
        for (std::uint32_t n : {8u, 32u, 128u}) {
            const auto m = c.make(n);
            const double ea = std::abs(surface_area(m) - c.area) / c.area;
            const double ev = std::abs(signed_volume(m) - c.volume) / c.volume;
            CHECK(ea < previous_area);
            CHECK(ev < previous_volume);
            previous_area = ea;
            previous_volume = ev;
        }
        // Second order in the angular step: at n = 128 the relative error is ~1e-3 or less.
        CHECK(previous_area < 2e-3);
        CHECK(previous_volume < 2e-3);
    }
}

TEST_CASE("tangents: along +u, right-handed, and nothing else changes") {
    const std::vector<std::pair<geo::MeshData, geo::MeshData>> pairs = {
        {geo::plane(2, 3, geo::Tangents::Yes), geo::plane(2, 3)},
        {geo::box(2, 3, geo::Tangents::Yes), geo::box(2, 3)},
        {geo::sphere(1, 7, 5, geo::Tangents::Yes), geo::sphere(1, 7, 5)},
        {geo::cone(1, 2, 7, 3, geo::Tangents::Yes), geo::cone(1, 2, 7, 3)},
        {geo::cylinder(1, 2, 7, 3, geo::Tangents::Yes), geo::cylinder(1, 2, 7, 3)},
        {geo::torus(1, 2, 7, 5, geo::Tangents::Yes), geo::torus(1, 2, 7, 5)},
    };
    for (const auto& [with, without] : pairs) {
        REQUIRE(with.has_tangents());
        CHECK(check_attributes(with).empty());
        const std::string frame = check_tangent_frame(with);
        CHECK_MESSAGE(frame.empty(), frame);
        geo::MeshData stripped = with;
        stripped.tangents.clear();
        CHECK(stripped == without);
    }
}

TEST_CASE("*_into reuses the output and gives the same mesh as the plain function") {
    geo::MeshData out;
    geo::sphere_into(out, 1.0f, 32, 16);
    const auto* storage = out.positions.data();
    geo::sphere_into(out, 2.0f, 16, 8); // smaller: no reallocation
    CHECK(out == geo::sphere(2.0f, 16, 8));
    CHECK(out.positions.data() == storage);
    geo::torus_into(out, 1.0f, 2.0f, 5, 4, geo::Tangents::Yes);
    CHECK(out == geo::torus(1.0f, 2.0f, 5, 4, geo::Tangents::Yes));
    geo::plane_into(out, 1.0f, 2);
    CHECK(out == geo::plane(1.0f, 2));
    geo::box_into(out, 1.0f, 2);
    CHECK(out == geo::box(1.0f, 2));
    geo::cone_into(out, 1.0f, 1.0f, 4, 2);
    CHECK(out == geo::cone(1.0f, 1.0f, 4, 2));
    geo::cylinder_into(out, 1.0f, 1.0f, 4, 2);
    CHECK(out == geo::cylinder(1.0f, 1.0f, 4, 2));
}

TEST_CASE("broken preconditions throw PreconditionError naming the function and the value") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    CHECK_THROWS_WITH_AS((void)geo::sphere(1.0f, 2, 4),
                         "geometry::sphere(): expected slices >= 3, got 2", PreconditionError);
    CHECK_THROWS_WITH_AS((void)geo::sphere(1.0f, 3, 1),
                         "geometry::sphere(): expected stacks >= 2, got 1", PreconditionError);
    CHECK_THROWS_WITH_AS((void)geo::sphere(0.0f, 3, 2),
                         "geometry::sphere(): expected finite radius > 0, got 0",
                         PreconditionError);
    CHECK_THROWS_WITH_AS((void)geo::sphere(nan, 3, 2),
                         "geometry::sphere(): expected finite radius > 0, got nan",
                         PreconditionError);
    CHECK_THROWS_AS((void)geo::sphere(inf, 3, 2), PreconditionError);
    CHECK_THROWS_AS((void)geo::sphere(-1.0f, 3, 2), PreconditionError);
    CHECK_THROWS_WITH_AS((void)geo::cone(1.0f, -0.5f, 3, 2),
                         "geometry::cone(): expected finite height > 0, got -0.5",
                         PreconditionError);
    CHECK_THROWS_WITH_AS((void)geo::plane(1.0f, 0),
                         "geometry::plane(): expected divisions >= 1, got 0", PreconditionError);
    CHECK_THROWS_AS((void)geo::plane(nan, 1), PreconditionError);
    CHECK_THROWS_AS((void)geo::box(-2.0f, 1), PreconditionError);
    CHECK_THROWS_AS((void)geo::box(1.0f, 0), PreconditionError);
    CHECK_THROWS_WITH_AS((void)geo::cone(1.0f, 1.0f, 3, 0),
                         "geometry::cone(): expected stacks >= 1, got 0", PreconditionError);
    CHECK_THROWS_AS((void)geo::cone(1.0f, 0.0f, 3, 1), PreconditionError);
    CHECK_THROWS_AS((void)geo::cone(1.0f, 1.0f, 2, 1), PreconditionError);
    CHECK_THROWS_AS((void)geo::cylinder(inf, 1.0f, 3, 1), PreconditionError);
    CHECK_THROWS_AS((void)geo::cylinder(1.0f, 1.0f, 3, 0), PreconditionError);
    CHECK_THROWS_WITH_AS((void)geo::torus(2.0f, 1.0f, 3, 3),
                         "geometry::torus(): expected outer_radius > inner_radius, got 1 <= 2",
                         PreconditionError);
    CHECK_THROWS_AS((void)geo::torus(0.0f, 1.0f, 3, 3), PreconditionError);
    CHECK_THROWS_AS((void)geo::torus(1.0f, 2.0f, 3, 2), PreconditionError);
    // Too large for 32-bit indices: refused before anything is allocated.
    CHECK_THROWS_WITH_AS((void)geo::box(1.0f, 40000),
                         "geometry::box(): mesh too large: 9600480006 vertices and 57600000000 "
                         "indices, at most 4294967295 of each fit 32-bit indices",
                         PreconditionError);
    CHECK_THROWS_AS((void)geo::sphere(1.0f, 100000, 100000), PreconditionError);
    CHECK_THROWS_AS((void)geo::plane(1.0f, 0xffffffffu), PreconditionError);
}
