// Catmull-Rom loops and the align frame: the maths the course's timed translate relies on.
#include <orrery/scene/curve.hpp>

#include <array>
#include <cmath>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/scene/transform.hpp>

using namespace orrery::scene;

namespace {

// test_3_1's loop, and an irregular one so symmetric coincidences cannot hide mistakes.
const std::vector<glm::vec3> course_loop = {{0, 0, 4}, {4, 0, 0}, {0, 0, -4}, {-4, 10, 0}};
const std::vector<glm::vec3> odd_loop = {{0, 0, 0}, {3, 1, -2}, {5, -1, 1}, {2, 4, 6}, {-3, 2, 1}};

bool near(glm::vec3 a, glm::vec3 b, float tol = 1e-5F) {
    return glm::length(a - b) <= tol;
}

} // namespace

TEST_CASE("catmull-rom: the segment matrix interpolates P1 at u=0 and P2 at u=1") {
    const glm::vec3 p0{-1, 2, 0}, p1{0, 0, 0}, p2{1, 1, 1}, p3{3, -2, 5};
    CHECK(near(catmull_rom_point(p0, p1, p2, p3, 0.0F), p1));
    CHECK(near(catmull_rom_point(p0, p1, p2, p3, 1.0F), p2));
    // Tension 1/2: the tangent at P1 is (P2 - P0) / 2, at P2 it is (P3 - P1) / 2.
    CHECK(near(catmull_rom_derivative(p0, p1, p2, p3, 0.0F), 0.5F * (p2 - p0)));
    CHECK(near(catmull_rom_derivative(p0, p1, p2, p3, 1.0F), 0.5F * (p3 - p1)));
    // The middle point of the course matrix: (-P0 + 9 P1 + 9 P2 - P3) / 16.
    CHECK(
        near(catmull_rom_point(p0, p1, p2, p3, 0.5F), (-p0 + 9.0F * p1 + 9.0F * p2 - p3) / 16.0F));
}

TEST_CASE("catmull-rom: the derivative is the derivative of the point") {
    const glm::vec3 p0{-1, 2, 0}, p1{0, 0, 0}, p2{1, 1, 1}, p3{3, -2, 5};
    for (float u = 0.05F; u < 1.0F; u += 0.1F) {
        const float h = 1e-3F;
        const glm::vec3 numeric =
            (catmull_rom_point(p0, p1, p2, p3, u + h) - catmull_rom_point(p0, p1, p2, p3, u - h)) /
            (2.0F * h);
        CHECK(near(catmull_rom_derivative(p0, p1, p2, p3, u), numeric, 1e-2F));
    }
}

TEST_CASE("catmull-rom loop: passes through every control point at laps k/N") {
    for (const auto* loop : {&course_loop, &odd_loop}) {
        const std::size_t n = loop->size();
        for (std::size_t k = 0; k < n; ++k) {
            const double laps = static_cast<double>(k) / static_cast<double>(n);
            CAPTURE(k);
            CHECK(near(catmull_rom_loop(*loop, laps).position, (*loop)[k]));
            CHECK(near(catmull_rom_loop(*loop, laps + 3.0).position, (*loop)[k])); // later laps
            CHECK(near(catmull_rom_loop(*loop, laps - 2.0).position, (*loop)[k])); // negative
        }
    }
}

TEST_CASE("catmull-rom loop: C1 across every segment boundary, the closing one included") {
    for (const auto* loop : {&course_loop, &odd_loop}) {
        const auto& p = *loop;
        const std::size_t n = p.size();
        for (std::size_t i = 0; i < n; ++i) {
            // End of segment i against the start of segment i+1 (mod n: i = n-1 closes the loop).
            const std::size_t j = (i + 1) % n;
            const glm::vec3 end_pos =
                catmull_rom_point(p[(i + n - 1) % n], p[i], p[(i + 1) % n], p[(i + 2) % n], 1.0F);
            const glm::vec3 end_der = catmull_rom_derivative(p[(i + n - 1) % n], p[i],
                                                             p[(i + 1) % n], p[(i + 2) % n], 1.0F);
            const glm::vec3 start_pos =
                catmull_rom_point(p[(j + n - 1) % n], p[j], p[(j + 1) % n], p[(j + 2) % n], 0.0F);
            const glm::vec3 start_der = catmull_rom_derivative(
                p[(j + n - 1) % n], p[j], p[(j + 1) % n], p[(j + 2) % n], 0.0F);
            CAPTURE(i);
            CHECK(near(end_pos, start_pos));
            CHECK(near(end_der, start_der));
            // And through the public loop function, from both sides of the boundary.
            const double at = static_cast<double>(i + 1) / static_cast<double>(n);
            const double eps = 1e-7;
            CHECK(near(catmull_rom_loop(p, at - eps).position,
                       catmull_rom_loop(p, at + eps).position, 1e-4F));
            CHECK(near(catmull_rom_loop(p, at - eps).derivative,
                       catmull_rom_loop(p, at + eps).derivative, 1e-4F));
        }
    }
}

TEST_CASE("catmull-rom loop: the period of a timed translate is exactly its time") {
    CurveTranslate curve{10.0, true, course_loop};
    for (double t : {0.0, 0.7, 2.5, 3.3, 9.99}) {
        const glm::mat4 a = op_matrix(curve, t);
        const glm::mat4 b = op_matrix(curve, t + 10.0);
        const glm::mat4 c = op_matrix(curve, t + 10.0 * 7);
        for (int col = 0; col < 4; ++col) {
            CHECK(near(glm::vec3(a[col]), glm::vec3(b[col]), 1e-4F));
            CHECK(near(glm::vec3(a[col]), glm::vec3(c[col]), 1e-4F));
        }
    }
    // One lap is exactly `time`: a quarter of the way round a 4-point loop sits on P1.
    CHECK(near(glm::vec3(op_matrix(curve, 2.5)[3]), course_loop[1]));
    const LoopLocation end = loop_location(4, 1.0);
    CHECK(end.segment == 0);
    CHECK(end.u == 0.0F);
}

TEST_CASE("catmull-rom loop: location stays in range, also for awkward inputs") {
    for (double laps : {0.0, 0.999999999999, -1e-17, 1e9 + 0.3, -3.75}) {
        const LoopLocation at = loop_location(4, laps);
        CAPTURE(laps);
        CHECK(at.segment < 4);
        CHECK(at.u >= 0.0F);
        CHECK(at.u < 1.0F);
    }
    CHECK(loop_location(4, 0.625).segment == 2);
    CHECK(loop_location(4, 0.625).u == doctest::Approx(0.5));
    CHECK(loop_location(4, -0.125).segment == 3); // -1/8 lap = 7/8 lap
}

TEST_CASE("catmull-rom loop: fewer than 4 points is a precondition error") {
    const std::vector<glm::vec3> three = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    CHECK_THROWS_AS((void)catmull_rom_loop(three, 0.5), orrery::PreconditionError);
}

TEST_CASE("align frame: orthonormal, right-handed, X along the tangent, Y near world up") {
    for (const glm::vec3 tangent :
         {glm::vec3(1, 0, 0), glm::vec3(0, 0, -3), glm::vec3(1, 2, 3), glm::vec3(-4, -0.5F, 2)}) {
        const glm::mat3 b = align_basis(tangent);
        CAPTURE(tangent.x);
        CHECK(near(b[0], glm::normalize(tangent)));
        CHECK(glm::dot(b[0], b[1]) == doctest::Approx(0.0).epsilon(1e-6));
        CHECK(glm::dot(b[0], b[2]) == doctest::Approx(0.0).epsilon(1e-6));
        CHECK(glm::dot(b[1], b[2]) == doctest::Approx(0.0).epsilon(1e-6));
        for (int i = 0; i < 3; ++i) {
            CHECK(glm::length(b[i]) == doctest::Approx(1.0));
        }
        CHECK(glm::determinant(b) == doctest::Approx(1.0));
        // The course's convention: Y is the reference up projected off the tangent (so Y·up > 0).
        CHECK(glm::dot(b[1], align_reference_up) > 0.0F);
    }
    // A horizontal tangent keeps the model upright: Y = world up exactly.
    CHECK(near(align_basis({0, 0, 1})[1], {0, 1, 0}));
}

TEST_CASE("align frame: exactly the documented formulas, GLM's rounding included") {
    // align_basis() takes |X x R| once for the parallel test and the normalisation; the result
    // must still be what the header's formulas give with glm::length and glm::normalize, bit for
    // bit (the planned and the plain evaluation both rely on it).
    const auto reference = [](glm::vec3 tangent) {
        const glm::vec3 x = tangent / glm::length(tangent);
        glm::vec3 z = glm::cross(x, align_reference_up);
        if (glm::length(z) < align_parallel_tolerance) {
            z = glm::cross(x, align_fallback_up);
        }
        z = glm::normalize(z);
        return glm::mat3(x, glm::cross(z, x), z);
    };
    for (int k = 0; k < 2000; ++k) {
        const float a = 0.37F * static_cast<float>(k);
        const glm::vec3 tangent(std::cos(a) * (1.0F + 0.01F * static_cast<float>(k)),
                                std::sin(1.7F * a) * 3.0F, std::cos(0.3F * a) - 0.5F);
        CAPTURE(k);
        CHECK(align_basis(tangent) == reference(tangent));
    }
    CHECK(align_basis({0, 2, 0}) == reference({0, 2, 0}));
    CHECK(align_basis({0, 1e-8F, 0}) == reference({0, 1e-8F, 0}));
}

TEST_CASE("align frame: defined fallback when the tangent is parallel to up, identity at zero") {
    for (const glm::vec3 tangent : {glm::vec3(0, 1, 0), glm::vec3(0, -2, 0)}) {
        const glm::mat3 b = align_basis(tangent);
        CHECK(near(b[0], glm::normalize(tangent)));
        CHECK(glm::determinant(b) == doctest::Approx(1.0));
        CHECK(near(b[2], glm::normalize(glm::cross(b[0], align_fallback_up))));
    }
    const glm::mat3 zero = align_basis({0, 0, 0});
    CHECK(near(zero[0], {1, 0, 0}));
    CHECK(near(zero[1], {0, 1, 0}));
    CHECK(near(zero[2], {0, 0, 1}));
}

namespace {

// The roll of frame b about its X axis from frame a (same X), in degrees.
double roll_degrees(const glm::mat3& a, const glm::mat3& b) {
    return glm::degrees(std::atan2(static_cast<double>(glm::dot(glm::cross(a[1], b[1]), a[0])),
                                   static_cast<double>(glm::dot(a[1], b[1]))));
}

} // namespace

TEST_CASE("carried align frame: one step is the documented formulas") {
    for (const glm::vec3 tangent :
         {glm::vec3{1, 0, 0}, glm::vec3{0.3F, -2, 5}, glm::vec3{-1, 1, 1}}) {
        for (const glm::vec3 previous : {glm::vec3{0, 1, 0}, glm::normalize(glm::vec3{1, 2, -1})}) {
            const glm::mat3 b = align_basis_after(tangent, previous);
            const glm::vec3 x = glm::normalize(tangent);
            const glm::vec3 z = glm::normalize(glm::cross(x, previous));
            CHECK(near(b[0], x));
            CHECK(near(b[2], z));
            CHECK(near(b[1], glm::normalize(glm::cross(z, x))));
            CHECK(glm::determinant(b) == doctest::Approx(1.0).epsilon(1e-5));
        }
    }
    // From world +Y it is the fixed-up frame; parallel or zero tangents fall back to it.
    CHECK(near(align_basis_after({0.3F, -2, 5}, align_reference_up)[1],
               align_basis({0.3F, -2, 5})[1]));
    CHECK(align_basis_after({0, 3, 0}, {0, 1, 0}) == align_basis({0, 3, 0}));
    CHECK(align_basis_after({0, 0, 0}, {0, 1, 0}) == glm::mat3(1.0F));
}

TEST_CASE("carried align frame: frames per lap") {
    CHECK(carried_align_frames(10.0, 1.0 / 60.0) == 600);
    CHECK(carried_align_frames(0.001, 1.0 / 60.0) == 1);
    CHECK(carried_align_frames(1e9, 1.0 / 60.0) == carried_align_max_frames);
    CHECK(carried_align_frames(10.0, 0.0) == carried_align_max_frames);
    CHECK(carried_align_frames(10.0, -1.0) == 1);
    CHECK(carried_align_frames(10.0, std::nan("")) == 1);
}

TEST_CASE("carried align frame: replays the frames drawn since the lap's start") {
    // Step by step, as the course's engine drew: Y_prev from +Y at laps 0, one frame per 1/600.
    constexpr std::uint32_t frames = 600;
    glm::vec3 y = align_reference_up;
    for (std::uint32_t k = 0; k <= 450; ++k) {
        const double laps = static_cast<double>(k) / frames;
        const glm::mat3 expected =
            align_basis_after(catmull_rom_loop(course_loop, laps).derivative, y);
        y = expected[1];
        if (k % 50 == 0) {
            CAPTURE(k);
            const glm::mat3 b = carried_align_basis(course_loop, laps, frames);
            CHECK(near(b[1], expected[1], 1e-4F));
            CHECK(near(b[0], expected[0], 1e-6F));
            // Each lap replays the same frames.
            CHECK(near(carried_align_basis(course_loop, laps + 2.0, frames)[1], b[1], 1e-4F));
        }
    }
    // The lap's first frame starts from world +Y: the fixed-up frame.
    CHECK(near(carried_align_basis(course_loop, 0.0, frames)[1],
               align_basis(catmull_rom_loop(course_loop, 0.0).derivative)[1]));
    CHECK(carried_align_basis(course_loop, std::nan(""), frames) ==
          carried_align_basis(course_loop, 0.0, frames));
    CHECK_THROWS_AS((void)carried_align_basis(course_loop, 0.5, 0), orrery::PreconditionError);
    CHECK_THROWS_AS((void)carried_align_basis(std::vector<glm::vec3>(3), 0.5, 60),
                    orrery::PreconditionError);
}

TEST_CASE("carried align frame: test_3_1's teapot rolls away from the fixed-up frame") {
    // The course's rule against align_basis() along test_3_1's loop (10 s a lap), at 60 frames/s:
    // a few degrees over the first half lap, up to about 68 degrees in the second half, where
    // the curve climbs to (-4, 10, 0) and comes back (an independent step-by-step computation in
    // double gave 16.5, 9.2, -23.3, -68.1 and -23.5 degrees at 0.5, 2.5, 5.5, 7.5 and 9.5 s).
    const auto roll_at = [](double seconds, std::uint32_t frames) {
        const double laps = seconds / 10.0;
        return roll_degrees(align_basis(catmull_rom_loop(course_loop, laps).derivative),
                            carried_align_basis(course_loop, laps, frames));
    };
    CHECK(roll_at(0.5, 600) == doctest::Approx(16.5).epsilon(0.02));
    CHECK(roll_at(2.5, 600) == doctest::Approx(9.2).epsilon(0.03));
    CHECK(roll_at(5.5, 600) == doctest::Approx(-23.3).epsilon(0.02));
    CHECK(roll_at(7.5, 600) == doctest::Approx(-68.1).epsilon(0.01));
    CHECK(roll_at(9.5, 600) == doctest::Approx(-23.5).epsilon(0.02));
    // The frame rate hardly matters: 30, 60 and 120 frames/s agree within a degree.
    for (double seconds = 0.25; seconds < 10.0; seconds += 0.5) {
        CAPTURE(seconds);
        CHECK(std::abs(roll_at(seconds, 300) - roll_at(seconds, 1200)) < 1.0);
    }
    // And the lap closes: just before the lap's end the frame is back within a degree of the
    // fixed-up one, which the next lap starts from.
    CHECK(std::abs(roll_at(9.999, 600)) < 1.0);
}
