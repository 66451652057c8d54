// Level of detail without GL: lod_chain() on the generator's primitives (counts fall by at least
// a quarter a level, errors do not decrease, every level is a valid mesh over the full mesh's
// vertices and within its error of the surface, a box keeps its face normals), and select_lod()'s
// thresholds and hysteresis.

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <vector>

#include <glm/geometric.hpp>

#include <orrery/geometry/primitives.hpp>
#include <orrery/geometry/result.hpp>
#include <orrery/render/culling.hpp>
#include <orrery/render/lod.hpp>

using namespace orrery;
using namespace orrery::render;

TEST_CASE("lod_chain: a sphere's levels halve towards a floor, stay on the sphere, within error") {
    const geometry::MeshData full = geometry::sphere(1.0f, 48, 24);
    const std::vector<LodLevel> chain = lod_chain(full);
    REQUIRE(chain.size() == 3); // LodChainOptions::max_levels
    std::size_t previous = full.triangle_count();
    float previous_error = 0.0f;
    for (const LodLevel& level : chain) {
        CAPTURE(level.mesh.triangle_count());
        CHECK(validate(level.mesh).ok());
        CHECK(level.mesh.triangle_count() * 4 <= previous * 3);
        CHECK(level.mesh.triangle_count() * 2 >= previous / 2); // aims at half, not far below
        CHECK(level.error >= previous_error);
        CHECK(level.error > 0.0f);
        CHECK(level.error < 0.5f); // radius 1: a coarse sphere, not a blob
        for (std::size_t v = 0; v < level.mesh.vertex_count(); ++v) {
            // Kept vertices of the full mesh: on the unit sphere, their normals unchanged.
            CHECK(glm::length(level.mesh.positions[v]) == doctest::Approx(1.0f).epsilon(1e-5));
            CHECK(glm::dot(level.mesh.normals[v], level.mesh.positions[v]) ==
                  doctest::Approx(1.0f).epsilon(1e-4));
        }
        // Every triangle of the level lies within its error of the surface (its centroid is the
        // deepest point of a triangle inscribed in the sphere up to a factor below 2), and faces
        // outwards (counter-clockwise seen from outside).
        for (std::size_t t = 0; t < level.mesh.indices.size(); t += 3) {
            const glm::vec3 a = level.mesh.positions[level.mesh.indices[t]];
            const glm::vec3 b = level.mesh.positions[level.mesh.indices[t + 1]];
            const glm::vec3 c = level.mesh.positions[level.mesh.indices[t + 2]];
            const glm::vec3 centroid = (a + b + c) / 3.0f;
            CHECK(1.0f - glm::length(centroid) <= 2.0f * level.error + 1e-4f);
            CHECK(glm::dot(glm::cross(b - a, c - a), centroid) >= 0.0f);
        }
        previous = level.mesh.triangle_count();
        previous_error = level.error;
    }
}

TEST_CASE("lod_chain: a box's levels keep each face's normal, the asteroid gets one level") {
    const geometry::MeshData box = geometry::box(2.0f, 3);
    const std::vector<LodLevel> chain = lod_chain(box);
    REQUIRE_FALSE(chain.empty());
    for (const LodLevel& level : chain) {
        CHECK(level.mesh.triangle_count() >= 12);
        CHECK(level.error < 1e-2f); // flat faces: merging inside them moves nothing
        for (std::size_t t = 0; t < level.mesh.indices.size(); t += 3) {
            const std::array<std::uint32_t, 3> v = {
                level.mesh.indices[t], level.mesh.indices[t + 1], level.mesh.indices[t + 2]};
            const glm::vec3 face =
                glm::normalize(glm::cross(level.mesh.positions[v[1]] - level.mesh.positions[v[0]],
                                          level.mesh.positions[v[2]] - level.mesh.positions[v[0]]));
            for (const std::uint32_t i : v) {
                CHECK(glm::dot(face, level.mesh.normals[i]) > 0.999f);
            }
        }
    }
    // The demo's rock (sphere 1 6 4, 36 triangles): one coarser level.
    const std::vector<LodLevel> rock = lod_chain(geometry::sphere(1.0f, 6, 4));
    REQUIRE(rock.size() >= 1);
    CHECK(rock[0].mesh.triangle_count() * 4 <= 36 * 3);
    CHECK(lod_chain(box, {.max_levels = 0}).empty());
    CHECK(lod_chain(geometry::MeshData{}).empty());
}

TEST_CASE("lod_chain: preconditions") {
    const geometry::MeshData box = geometry::box(1.0f, 1);
    CHECK_THROWS_AS((void)lod_chain(box, {.ratio = 1.0f}), PreconditionError);
    CHECK_THROWS_AS((void)lod_chain(box, {.max_levels = -1}), PreconditionError);
    CHECK_THROWS_AS((void)lod_chain(box, {.min_triangles = 0}), PreconditionError);
    geometry::MeshData broken = box;
    broken.indices.pop_back();
    CHECK_THROWS_AS((void)lod_chain(broken), PreconditionError);
    broken = box;
    broken.indices[0] = static_cast<std::uint32_t>(box.vertex_count());
    CHECK_THROWS_AS((void)lod_chain(broken), PreconditionError);
}

TEST_CASE("select_lod: the coarsest level within the pixel error, entered with a margin") {
    // Levels 1-3 with errors 0.1, 0.2, 0.4 model units; 1 pixel allowed, hysteresis 0.25: level
    // k may be entered below 0.75 / error_k pixels per unit and kept up to 1 / error_k.
    const std::array<float, 3> errors = {0.1f, 0.2f, 0.4f};
    const auto pick = [&](float pixels_per_unit, int previous) {
        return select_lod(errors, pixels_per_unit, 1.0f, previous, 0.25f);
    };
    CHECK(select_lod({}, 1.0f, 1.0f, 0, 0.25f) == 0); // no chain: the full mesh
    CHECK(pick(100.0f, 0) == 0);
    CHECK(pick(7.4f, 0) == 1); // 0.74 px at level 1
    CHECK(pick(3.7f, 0) == 2);
    CHECK(pick(1.8f, 0) == 3);
    CHECK(pick(0.01f, 0) == 3); // never past the last level
    // Between entering and keeping (level 1: 7.5 to 10 pixels per unit) the level stays.
    CHECK(pick(9.0f, 0) == 0);
    CHECK(pick(9.0f, 1) == 1);
    CHECK(pick(10.5f, 1) == 0); // beyond its limit: finer at once
    // Coming from a coarser level, the coarsest that may still be kept.
    CHECK(pick(4.5f, 3) == 2); // level 3 needs <= 2.5, level 2 may be kept up to 5
    CHECK(pick(4.5f, 2) == 2);
    CHECK(pick(4.5f, 1) == 1);
    CHECK(pick(4.5f, 0) == 1);
    // A zoom in and out through the band switches once each way, not at every frame.
    int level = 0;
    int switches = 0;
    for (const float ppu :
         {12.0f, 10.0f, 9.0f, 8.0f, 7.6f, 7.4f, 7.6f, 8.0f, 9.5f, 10.0f, 10.2f, 9.0f, 7.6f}) {
        const int next = pick(ppu, level);
        switches += next != level ? 1 : 0;
        level = next;
    }
    CHECK(switches == 2);
    CHECK(level == 0);
    // Without hysteresis the choice is a pure function of the size.
    CHECK(select_lod(errors, 9.0f, 1.0f, 0, 0.0f) == 1);
    CHECK(select_lod(errors, 9.0f, 1.0f, 3, 0.0f) == 1);
}

TEST_CASE("volume_sphere: the sphere of a closed mesh's volume, none for a flat or open mesh") {
    // A fine sphere: nearly the unit sphere (the polyhedron inside it has a little less volume).
    const auto ball = volume_sphere(geometry::sphere(1.0f, 48, 24));
    REQUIRE(ball.has_value());
    CHECK(ball->radius == doctest::Approx(1.0).epsilon(0.005));
    CHECK(ball->radius < 1.0f);
    CHECK(glm::length(ball->center) < 1e-4f);
    // A box of side 2 (volume 8): (3 * 8 / (4 pi))^(1/3) = 1.2407; moved, its centroid moves.
    geometry::MeshData box = geometry::box(2.0f, 3);
    for (glm::vec3& p : box.positions) {
        p += glm::vec3(5.0f, -1.0f, 2.0f);
    }
    const auto cube = volume_sphere(box);
    REQUIRE(cube.has_value());
    CHECK(cube->radius == doctest::Approx(1.2407).epsilon(1e-3));
    CHECK(glm::length(cube->center - glm::vec3(5.0f, -1.0f, 2.0f)) < 1e-4f);
    // A plane encloses nothing; an inside-out ball encloses a negative volume.
    CHECK_FALSE(volume_sphere(geometry::plane(2.0f, 3)).has_value());
    geometry::MeshData inside_out = geometry::sphere(1.0f, 16, 8);
    for (std::size_t t = 0; t < inside_out.indices.size(); t += 3) {
        std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);
    }
    CHECK_FALSE(volume_sphere(inside_out).has_value());
    geometry::MeshData broken = geometry::sphere(1.0f, 8, 4);
    broken.indices.pop_back();
    CHECK_THROWS_AS((void)volume_sphere(broken), PreconditionError);
}

TEST_CASE("inner_radius: the ball seeing only back faces, none for open, concave or inverted "
          "meshes") {
    // A sphere of 48 x 24 quads (two triangles each): every plane is at least cos(pi / 48)^2 from
    // the centre (the nearest corner of a quad is within pi / 48 of its centre in both angles).
    const float ball = inner_radius(geometry::sphere(1.0f, 48, 24), glm::vec3(0.0f));
    CHECK(ball > 0.9957f);
    CHECK(ball < 1.0f);
    // A box of side 2: its faces are 1 from the centre; half a unit off centre, 0.5 from one.
    const geometry::MeshData box = geometry::box(2.0f, 3);
    CHECK(inner_radius(box, glm::vec3(0.0f)) == doctest::Approx(1.0f).epsilon(1e-5));
    CHECK(inner_radius(box, glm::vec3(0.5f, 0.0f, 0.0f)) == doctest::Approx(0.5f).epsilon(1e-5));
    // Outside the box some face turns its front to the point. A plane (facing +Y) shows its
    // back to a point below it, as far as the plane is; to a point on it or above, its front.
    CHECK(inner_radius(box, glm::vec3(2.0f, 0.0f, 0.0f)) == 0.0f);
    CHECK(inner_radius(geometry::plane(2.0f, 3), glm::vec3(0.0f, -1.0f, 0.0f)) ==
          doctest::Approx(1.0f));
    CHECK(inner_radius(geometry::plane(2.0f, 3), glm::vec3(0.0f)) == 0.0f);
    CHECK(inner_radius(geometry::plane(2.0f, 3), glm::vec3(0.0f, 1.0f, 0.0f)) == 0.0f);
    // A torus around its centre shows its inner faces to it; inside out, the sphere shows all.
    CHECK(inner_radius(geometry::torus(0.5f, 1.0f, 16, 8), glm::vec3(0.0f)) == 0.0f);
    geometry::MeshData inside_out = geometry::sphere(1.0f, 16, 8);
    for (std::size_t t = 0; t < inside_out.indices.size(); t += 3) {
        std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);
    }
    CHECK(inner_radius(inside_out, glm::vec3(0.0f)) == 0.0f);
    CHECK(inner_radius(geometry::MeshData{}, glm::vec3(0.0f)) == 0.0f);
}
