// Bezier patch sets: the .patch reader, evaluation against an independent de Casteljau, normals
// against finite differences, the degenerate-edge fallback, and the teapot.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include <glm/geometric.hpp>

#include <orrery/geometry/bezier.hpp>

#include "mesh_checks.hpp"

namespace geo = orrery::geometry;
using namespace orrery::test;

namespace {

// The repository's own teapot (data/README.md); test_teapot.cpp compares it with the course's.
const std::filesystem::path teapot_path =
    std::filesystem::path(ORRERY_SOURCE_DIR) / "data" / "teapot.patch";

// Loads the teapot (always present: it is part of the repository).
bool load_teapot(geo::PatchSet& out) {
    auto set = geo::read_patches(teapot_path);
    REQUIRE_MESSAGE(set.ok(), (set.ok() ? "" : set.error().describe()));
    out = std::move(set.value());
    return true;
}

// de Casteljau on four points: repeated linear interpolation, no Bernstein polynomials.
glm::dvec3 casteljau(std::array<glm::dvec3, 4> p, double t) {
    for (int level = 3; level > 0; --level) {
        for (int k = 0; k < level; ++k) {
            p[static_cast<std::size_t>(k)] =
                (1 - t) * p[static_cast<std::size_t>(k)] + t * p[static_cast<std::size_t>(k + 1)];
        }
    }
    return p[0];
}

// The surface point by de Casteljau: along each row with u, then down the column with v.
glm::dvec3 reference_point(const geo::PatchSet& set, std::size_t patch, double u, double v) {
    std::array<glm::dvec3, 4> column;
    for (std::size_t r = 0; r < 4; ++r) {
        std::array<glm::dvec3, 4> row;
        for (std::size_t c = 0; c < 4; ++c) {
            row[c] = glm::dvec3(set.points[set.patches[patch][4 * r + c]]);
        }
        column[r] = casteljau(row, u);
    }
    return casteljau(column, v);
}

// One hand-made patch: a bumpy square over [0,3]^2 in the XY plane, so z is its height field.
geo::PatchSet bumpy_patch() {
    geo::PatchSet set;
    set.patches.push_back({});
    for (std::uint32_t r = 0; r < 4; ++r) {
        for (std::uint32_t c = 0; c < 4; ++c) {
            set.patches[0][4 * r + c] = 4 * r + c;
            const float z = (r == 1 || r == 2) && (c == 1 || c == 2) ? 1.5f : 0.0f;
            set.points.emplace_back(static_cast<float>(c), static_cast<float>(r),
                                    z + 0.1f * static_cast<float>(c));
        }
    }
    return set;
}

// Whether the ray origin + t dir, t > 0, crosses triangle (a, b, c) (Moller-Trumbore).
bool ray_hits(const glm::dvec3& origin, const glm::dvec3& dir, const glm::dvec3& a,
              const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(dir, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) {
        return false;
    }
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / det;
    if (u < 0 || u > 1) {
        return false;
    }
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) / det;
    if (v < 0 || u + v > 1) {
        return false;
    }
    return glm::dot(e2, q) / det > 1e-9;
}

} // namespace

TEST_CASE("patch evaluation equals an independent de Casteljau evaluation") {
    const geo::PatchSet set = bumpy_patch();
    for (double u : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
        for (double v : {0.0, 0.25, 0.61, 1.0}) {
            const auto s = geo::evaluate_patch(set, 0, u, v);
            const glm::dvec3 ref = reference_point(set, 0, u, v);
            CHECK(glm::length(s.position - ref) < 1e-12);
            // Derivatives against central differences of the reference.
            const double h = 1e-6;
            const glm::dvec3 du =
                (reference_point(set, 0, u + h, v) - reference_point(set, 0, u - h, v)) / (2 * h);
            const glm::dvec3 dv =
                (reference_point(set, 0, u, v + h) - reference_point(set, 0, u, v - h)) / (2 * h);
            CHECK(glm::length(s.d_du - du) < 1e-6);
            CHECK(glm::length(s.d_dv - dv) < 1e-6);
        }
    }
    // u runs along a row (x here), v down the rows (y): the normal of this patch faces +Z.
    CHECK(geo::patch_normal(set, 0, 0.5, 0.5).z > 0.99);
}

TEST_CASE("tessellation: layout, counts, positions and normals of a single patch") {
    const geo::PatchSet set = bumpy_patch();
    for (std::uint32_t level : {1u, 2u, 5u, 16u}) {
        INFO("level " << level);
        const geo::MeshData m = geo::tessellate(set, level);
        const std::uint32_t row = level + 1;
        REQUIRE(m.vertex_count() == std::size_t{row} * row);
        REQUIRE(m.indices.size() == 6u * level * level);
        CHECK(geo::bezier_sizes(1, level) ==
              geo::MeshSizes{std::uint64_t{row} * row, 6ull * level * level});
        CHECK(check_attributes(m).empty());
        const std::string winding = check_winding(m);
        CHECK_MESSAGE(winding.empty(), winding);
        for (std::uint32_t j = 0; j <= level; ++j) {
            for (std::uint32_t i = 0; i <= level; ++i) {
                const double u = double(i) / level, v = double(j) / level;
                const std::size_t k = j * row + i;
                CHECK(glm::length(glm::dvec3(m.positions[k]) - reference_point(set, 0, u, v)) <
                      1e-5);
                CHECK(m.uvs[k] == glm::vec2(float(u), float(v)));
                const glm::dvec3 n = geo::patch_normal(set, 0, u, v);
                CHECK(glm::length(glm::dvec3(m.normals[k]) - n) < 1e-6);
            }
        }
    }
    CHECK_THROWS_AS((void)geo::tessellate(set, 0), orrery::PreconditionError);
    geo::PatchSet broken = set;
    broken.patches[0][5] = 99;
    CHECK_THROWS_AS((void)geo::tessellate(broken, 2), orrery::PreconditionError);
}

TEST_CASE("teapot.patch is read as 32 patches of 306 points") {
    geo::PatchSet teapot;
    if (!load_teapot(teapot)) {
        return;
    }
    CHECK(teapot.patches.size() == 32);
    CHECK(teapot.points.size() == 306);
    CHECK(teapot.points[0] == glm::vec3(1.4f, 0.0f, 2.4f));
    CHECK(teapot.points[305] == glm::vec3(1.425f, -0.798f, 0.0f));
    CHECK(teapot.patches[0][15] == 15);
    CHECK(teapot.patches[31][12] == 293);
}

TEST_CASE("teapot at level 10: 6400 triangles, unit outward normals, finite everywhere") {
    geo::PatchSet teapot;
    if (!load_teapot(teapot)) {
        return;
    }
    const geo::MeshData m = geo::tessellate(teapot, 10, geo::Tangents::Yes);
    CHECK(m.triangle_count() == 32 * 2 * 10 * 10);
    CHECK(m.vertex_count() == 32 * 11 * 11);
    const std::string attributes = check_attributes(m);
    CHECK_MESSAGE(attributes.empty(), attributes);
    // The patches are oriented outward: the teapot body encloses a positive volume.
    CHECK(signed_volume(m) > 20.0);
    // Every non-degenerate triangle's winding agrees with the normals at its corners.
    // (Triangles touching a collapsed edge are degenerate-free here: the collapsed edge gives
    // triangles with two distinct corners only in the quad's other half, so skip zero area.)
    std::size_t disagree = 0, checked = 0;
    for (std::size_t k = 0; k < m.indices.size(); k += 3) {
        const glm::dvec3 a(m.positions[m.indices[k]]);
        const glm::dvec3 face = glm::cross(glm::dvec3(m.positions[m.indices[k + 1]]) - a,
                                           glm::dvec3(m.positions[m.indices[k + 2]]) - a);
        if (glm::length(face) < 1e-9) {
            continue;
        }
        ++checked;
        for (std::size_t c = 0; c < 3; ++c) {
            if (glm::dot(face, glm::dvec3(m.normals[m.indices[k + c]])) <= 0.0) {
                ++disagree;
            }
        }
    }
    CHECK(checked > 6000);
    CHECK(disagree == 0);
    // Degenerate points: the top of the lid (highest y) faces up, the centre of the bottom
    // (lowest y, on the axis) faces down; both come from the inset fallback.
    std::size_t top = 0, bottom = 0;
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
        if (m.positions[i].y > m.positions[top].y) {
            top = i;
        }
        if (m.positions[i].y < m.positions[bottom].y ||
            (m.positions[i].y == m.positions[bottom].y &&
             std::hypot(m.positions[i].x, m.positions[i].z) <
                 std::hypot(m.positions[bottom].x, m.positions[bottom].z))) {
            bottom = i;
        }
    }
    CHECK(m.normals[top].y > 0.999f);
    CHECK(m.normals[bottom].y < -0.999f);
}

TEST_CASE("every teapot patch faces outward: a ray along its normal leaves the teapot") {
    geo::PatchSet teapot;
    if (!load_teapot(teapot)) {
        return;
    }
    const geo::MeshData m = geo::tessellate(teapot, 10);
    // From a point inside each patch, step off the surface along the normal and count crossings of
    // the whole teapot: an outward normal leaves through an even number of surfaces (usually none),
    // an inward one would cross the far side of the body once more.
    for (std::size_t p = 0; p < teapot.patches.size(); ++p) {
        INFO("patch " << p);
        // Off the tessellation grid lines, so the ray does not graze shared triangle edges.
        const glm::dvec3 n = geo::patch_normal(teapot, p, 0.43, 0.57);
        const glm::dvec3 origin = geo::evaluate_patch(teapot, p, 0.43, 0.57).position + 1e-4 * n;
        int crossings = 0;
        for (std::size_t k = 0; k < m.indices.size(); k += 3) {
            crossings += ray_hits(origin, n, glm::dvec3(m.positions[m.indices[k]]),
                                  glm::dvec3(m.positions[m.indices[k + 1]]),
                                  glm::dvec3(m.positions[m.indices[k + 2]]))
                             ? 1
                             : 0;
        }
        CHECK(crossings % 2 == 0);
    }
}

TEST_CASE("Bezier tangents follow +u with a right-handed frame") {
    const geo::MeshData m = geo::tessellate(bumpy_patch(), 6, geo::Tangents::Yes);
    CHECK(check_attributes(m).empty());
    const std::string frame = check_tangent_frame(m);
    CHECK_MESSAGE(frame.empty(), frame);
}

TEST_CASE("teapot normals agree with finite differences except at documented degenerate points") {
    geo::PatchSet teapot;
    if (!load_teapot(teapot)) {
        return;
    }
    std::size_t degenerate = 0;
    for (std::size_t p = 0; p < teapot.patches.size(); ++p) {
        for (double u : {0.0, 0.2, 0.5, 0.8, 1.0}) {
            for (double v : {0.0, 0.3, 0.5, 0.7, 1.0}) {
                INFO("patch " << p << " u " << u << " v " << v);
                const glm::dvec3 n = geo::patch_normal(teapot, p, u, v);
                REQUIRE(std::isfinite(n.x));
                REQUIRE(std::isfinite(n.y));
                REQUIRE(std::isfinite(n.z));
                CHECK(std::abs(glm::length(n) - 1.0) < 1e-12);
                // One-sided differences stay inside [0,1]^2.
                const double h = 1e-5;
                const double u0 = std::min(u, 1 - h), v0 = std::min(v, 1 - h);
                const glm::dvec3 s = reference_point(teapot, p, u0, v0);
                const glm::dvec3 fu = reference_point(teapot, p, u0 + h, v0) - s;
                const glm::dvec3 fv = reference_point(teapot, p, u0, v0 + h) - s;
                const glm::dvec3 cross = glm::cross(fu, fv);
                if (glm::length(cross) < 1e-14) {
                    // A collapsed edge: the finite difference has no direction there either.
                    // The fallback is the limit from inside the patch.
                    ++degenerate;
                    const glm::dvec3 inside =
                        geo::patch_normal(teapot, p, u + 0.02 * (0.5 - u), v + 0.02 * (0.5 - v));
                    CHECK(glm::dot(n, inside) > 0.9);
                    continue;
                }
                CHECK(glm::dot(n, glm::normalize(cross)) > 0.999);
            }
        }
    }
    // The lid top and the bottom centre collapse edges of 8 patches (4 each).
    CHECK(degenerate > 0);
}

namespace {

// Random patch sets for the float-against-double tests: smooth bumps, patches far from the
// origin (offset 1000, so the float path's per-patch origin matters), and patches with a
// collapsed edge (a row or a column of four equal control points, as the teapot's lid has).
geo::PatchSet random_patches(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> jitter(-0.4f, 0.4f);
    geo::PatchSet set;
    for (std::uint32_t p = 0; p < 24; ++p) {
        const float offset = p % 3 == 1 ? 1000.0f : 0.0f;
        const std::uint32_t collapse = p % 4; // 0: none, 1: row 0, 2: column 3, 3: row 3
        std::array<std::uint32_t, 16> patch{};
        for (std::uint32_t r = 0; r < 4; ++r) {
            for (std::uint32_t c = 0; c < 4; ++c) {
                glm::vec3 q(static_cast<float>(c) + jitter(rng),
                            static_cast<float>(r) + jitter(rng), jitter(rng) * 3.0f);
                if ((collapse == 1 && r == 0) || (collapse == 3 && r == 3)) {
                    q = glm::vec3(1.5f, static_cast<float>(r), 0.0f);
                } else if (collapse == 2 && c == 3) {
                    q = glm::vec3(3.0f, 1.5f, 0.0f);
                }
                patch[4 * r + c] = static_cast<std::uint32_t>(set.points.size());
                set.points.push_back(q + glm::vec3(offset, 0.0f, offset));
            }
        }
        set.patches.push_back(patch);
    }
    return set;
}

// The largest |control point| of a patch: the scale its float positions round at.
double patch_scale(const geo::PatchSet& set, std::size_t p) {
    double scale = 0.0;
    for (std::uint32_t k : set.patches[p]) {
        scale = std::max(scale, glm::length(glm::dvec3(set.points[k])));
    }
    return scale;
}

// The diagonal of the box around a patch's control points.
double patch_size(const geo::PatchSet& set, std::size_t p) {
    glm::dvec3 lo(set.points[set.patches[p][0]]), hi = lo;
    for (std::uint32_t k : set.patches[p]) {
        lo = glm::min(lo, glm::dvec3(set.points[k]));
        hi = glm::max(hi, glm::dvec3(set.points[k]));
    }
    return glm::length(hi - lo);
}

struct FloatError {
    double position = 0.0; ///< |float - double| / patch_scale
    double normal = 0.0;   ///< |float - double| of the unit normals
    double tangent = 0.0;  ///< the same for tangents, where the normal is well-defined
};

// Tessellates `set` at `level` with tangents and compares every vertex with the double
// evaluation (evaluate_patch, patch_normal): what the tessellator computed before it worked in
// float, up to the final rounding to float.
FloatError float_error(const geo::PatchSet& set, std::uint32_t level) {
    const geo::MeshData m = geo::tessellate(set, level, geo::Tangents::Yes);
    const std::uint32_t row = level + 1;
    FloatError e;
    for (std::size_t p = 0; p < set.patches.size(); ++p) {
        const double scale = patch_scale(set, p);
        const double size = patch_size(set, p);
        for (std::uint32_t j = 0; j <= level; ++j) {
            for (std::uint32_t i = 0; i <= level; ++i) {
                const std::size_t k = p * row * row + j * row + i;
                const double u = double(i) / level, v = double(j) / level;
                const geo::PatchSample s = geo::evaluate_patch(set, p, u, v);
                const glm::dvec3 n = geo::patch_normal(set, p, u, v);
                e.position = std::max(e.position,
                                      glm::length(glm::dvec3(m.positions[k]) - s.position) / scale);
                e.normal = std::max(e.normal, glm::length(glm::dvec3(m.normals[k]) - n));
                // Tangents away from collapsed edges, where both derivatives have a direction
                // of their own: on such an edge both evaluations take dS/du from a point moved
                // into the patch (patch_normal's insets), not from the vertex itself.
                const glm::dvec3 cross = glm::cross(s.d_du, s.d_dv);
                if (glm::length(s.d_du) > 1e-2 * size && glm::length(s.d_dv) > 1e-2 * size &&
                    glm::length(cross) > 1e-2 * glm::length(s.d_du) * glm::length(s.d_dv)) {
                    const glm::dvec3 t = glm::normalize(s.d_du - glm::dot(s.d_du, n) * n);
                    e.tangent =
                        std::max(e.tangent, glm::length(glm::dvec3(glm::vec3(m.tangents[k])) - t));
                }
            }
        }
    }
    return e;
}

// The tessellator's float results against double: positions within 4e-6 of the patch's scale
// (one rounding of the double row curves, a 4-term float blend and the origin added back: about
// 8 roundings of 2^-24 relative to the scale, 5e-7; observed 1e-7), normals and tangents within
// 1e-4 (the worst case bezier_surface.cpp's `keep_float` guarantees where it keeps float, and
// elsewhere the double values are used; observed 3e-6).
constexpr double float_position_tolerance = 4e-6;
constexpr double float_normal_tolerance = 1e-4;

} // namespace

TEST_CASE("tessellation in float agrees with the double evaluation: random patches") {
    FloatError worst;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        for (std::uint32_t level : {1u, 3u, 16u, 61u}) {
            CAPTURE(seed);
            CAPTURE(level);
            const FloatError e = float_error(random_patches(seed), level);
            CHECK(e.position <= float_position_tolerance);
            CHECK(e.normal <= float_normal_tolerance);
            CHECK(e.tangent <= float_normal_tolerance);
            worst.position = std::max(worst.position, e.position);
            worst.normal = std::max(worst.normal, e.normal);
            worst.tangent = std::max(worst.tangent, e.tangent);
        }
    }
    MESSAGE("largest float-double difference: positions "
            << worst.position << " of the scale, normals " << worst.normal << ", tangents "
            << worst.tangent);
}

TEST_CASE("tessellation in float agrees with the double evaluation: the teapot") {
    geo::PatchSet teapot;
    if (!load_teapot(teapot)) {
        return;
    }
    for (std::uint32_t level : {1u, 7u, 10u, 64u, 176u}) {
        CAPTURE(level);
        const FloatError e = float_error(teapot, level);
        CHECK(e.position <= float_position_tolerance);
        CHECK(e.normal <= float_normal_tolerance);
        CHECK(e.tangent <= float_normal_tolerance);
        MESSAGE("level " << level << ": positions " << e.position << ", normals " << e.normal
                         << ", tangents " << e.tangent);
    }
}

TEST_CASE("tessellation: a collapsed edge is one point, with the double fallback's normal") {
    const geo::PatchSet set = random_patches(9);
    for (std::uint32_t level : {2u, 9u, 40u}) {
        const geo::MeshData m = geo::tessellate(set, level);
        const std::uint32_t row = level + 1;
        for (std::size_t p = 0; p < set.patches.size(); ++p) {
            if (p % 4 != 1) { // row 0 collapsed: the v = 0 edge of the grid
                continue;
            }
            CAPTURE(p);
            const std::size_t first = p * row * row;
            for (std::uint32_t i = 0; i <= level; ++i) {
                CHECK(m.positions[first + i] == m.positions[first]);
                CHECK(m.normals[first + i] ==
                      glm::vec3(geo::patch_normal(set, p, double(i) / level, 0.0)));
            }
        }
    }
}

TEST_CASE(".patch reader: malformed files report file:line and what is wrong") {
    struct Bad {
        const char* text;
        int line;
        const char* message;
    };
    const std::string sixteen = "0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15";
    std::string points = "16\n";
    for (int i = 0; i < 16; ++i) {
        points += " 1, 2, 3\n";
    }
    const std::string good = "1\n" + sixteen + "\n" + points;
    REQUIRE(geo::parse_patches(good, "good.patch").ok());
    // CRLF and a missing final newline are fine.
    std::string crlf;
    for (char c : good) {
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    }
    CHECK(geo::parse_patches(crlf, "crlf.patch").ok());
    CHECK(geo::parse_patches(good.substr(0, good.size() - 1), "nofinal.patch").ok());

    const std::string no_last_point = "1\n" + sixteen + "\n16\n 1, 2, 3\n";
    const std::string out_of_range = "1\n0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,16\n" + points;
    const std::string trailing = good + "junk\n";
    const std::string bad_point = "1\n" + sixteen + "\n1\n 1, x, 3\n";
    const std::string nan_point = "1\n" + sixteen + "\n1\n 1, nan, 3\n";
    const std::string two_coords = "1\n" + sixteen + "\n1\n 1, 2\n";
    const std::string huge_points = "1\n" + sixteen + "\n99999999999\n 1, 2, 3\n";
    const Bad cases[] = {
        {"", 1, "unexpected end of file, expected the patch count"},
        {"x\n", 1, "bad patch count: expected a whole number, got 'x'"},
        {"-1\n", 1, "bad patch count: expected a whole number, got '-1'"},
        // No patches: the generator would write an empty model.
        {"0\n", 1, "the patch count is 0: a patch file needs at least one patch"},
        {"0\n0\n", 1, "the patch count is 0: a patch file needs at least one patch"},
        // The number rule (one sign; see test_model_file.cpp) and no raw bytes in messages.
        {"1\n"
         "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n1\n 1, +-2, 3\n",
         4, "control point 1: expected a number, got '+-2'"},
        {"1\n"
         "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n1\n 1, 2\x1b]0;x\x07, 3\n",
         4, "control point 1: expected a number, got '2\\x1B]0;x\\x07'"},
        {"2\n0,1\n", 2, "patch 1: expected 16 comma-separated values, got 2"},
        {"1\n", 2, "unexpected end of file, expected patch 1 of 1"},
        {"1\n0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,a\n", 2,
         "patch 1: expected a whole number, got 'a'"},
        {"1\n0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16\n", 2,
         "patch 1: expected 16 comma-separated values, got more"},
        {"999999999\n0\n", 2, "patch 1: expected 16 comma-separated values, got 1"},
        {no_last_point.c_str(), 5, "unexpected end of file, expected control point 2 of 16"},
        {out_of_range.c_str(), 2,
         "patch 1: control point index 16 is out of range (the file has 16 points)"},
        {trailing.c_str(), 20,
         "unexpected text after the last control point (the counts say 16 points)"},
        {bad_point.c_str(), 4, "control point 1: expected a number, got 'x'"},
        {nan_point.c_str(), 4, "control point 1: number 'nan' is not finite"},
        {two_coords.c_str(), 4, "control point 1: expected 3 comma-separated values, got 2"},
        {huge_points.c_str(), 5, "unexpected end of file, expected control point 2 of 99999999999"},
    };
    for (const Bad& c : cases) {
        INFO(c.text);
        const auto r = geo::parse_patches(c.text, "t.patch");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().file == "t.patch");
        CHECK(r.error().line == c.line);
        CHECK(r.error().message == c.message);
    }
    const auto missing = geo::read_patches("no/such/file.patch");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().describe().find("no/such/file.patch: cannot open") == 0);
}
