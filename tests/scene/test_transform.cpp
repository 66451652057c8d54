// Transform composition: document order, the course's OpenGL call order.
#include <orrery/scene/transform.hpp>

#include <limits>
#include <vector>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

using namespace orrery::scene;

namespace {
bool near(glm::vec3 a, glm::vec3 b, float tol = 1e-5F) {
    return glm::length(a - b) <= tol;
}
glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
    return glm::vec3(m * glm::vec4(p, 1.0F));
}
} // namespace

TEST_CASE("transform: each operation alone") {
    CHECK(near(apply(op_matrix(Translate{{1, 2, 3}}, 0), {1, 1, 1}), {2, 3, 4}));
    CHECK(near(apply(op_matrix(Scale{{2, 3, 4}}, 0), {1, 1, 1}), {2, 3, 4}));
    // glRotatef: counter-clockwise about the axis seen from its tip. 90° about +Y takes +X to -Z.
    CHECK(near(apply(op_matrix(Rotate{90.0F, {0, 1, 0}}, 0), {1, 0, 0}), {0, 0, -1}));
    CHECK(near(apply(op_matrix(Rotate{90.0F, {1, 0, 0}}, 0), {0, 1, 0}), {0, 0, 1}));
    CHECK(
        near(apply(op_matrix(Rotate{-90.0F, {1, 0, 0}}, 0), {0, 0, 1}), {0, 1, 0})); // Z-up teapot
}

TEST_CASE("transform: document order, the last listed acts on the vertices first") {
    // test_4_3's box: scale 0.2 then translate (2.5, 1, -2.5) puts the origin at (0.5, 0.2, -0.5).
    const std::vector<TransformOp> scale_then_translate = {Scale{{0.2F, 0.2F, 0.2F}},
                                                           Translate{{2.5F, 1.0F, -2.5F}}};
    CHECK(near(apply(compose(scale_then_translate, 0), {0, 0, 0}), {0.5F, 0.2F, -0.5F}));
    // The other order keeps the full offset.
    const std::vector<TransformOp> translate_then_scale = {Translate{{2.5F, 1.0F, -2.5F}},
                                                           Scale{{0.2F, 0.2F, 0.2F}}};
    CHECK(near(apply(compose(translate_then_scale, 0), {0, 0, 0}), {2.5F, 1.0F, -2.5F}));
    // test_2_4: rotate 45° about Y, then translate 3.5 along X: a point on the radius-3.5 circle.
    const std::vector<TransformOp> orbit = {Rotate{45.0F, {0, 1, 0}}, Translate{{3.5F, 0, 0}}};
    const glm::vec3 p = apply(compose(orbit, 0), {0, 0, 0});
    CHECK(glm::length(p) == doctest::Approx(3.5));
    CHECK(near(p, {3.5F * 0.70710678F, 0, -3.5F * 0.70710678F}));
    CHECK(compose({}, 0) == glm::mat4(1.0F));
}

TEST_CASE("transform: a timed rotation turns 360 degrees every `time` seconds") {
    CHECK(timed_rotation_degrees(3.0, 0.0) == doctest::Approx(0.0));
    CHECK(timed_rotation_degrees(3.0, 0.75) == doctest::Approx(90.0));
    CHECK(timed_rotation_degrees(3.0, 3.75) == doctest::Approx(90.0));
    CHECK(timed_rotation_degrees(3.0, -0.75) == doctest::Approx(270.0));
    CHECK(timed_rotation_degrees(3.0, 3.0) == doctest::Approx(0.0));
    CHECK(timed_rotation_degrees(3.0, std::numeric_limits<double>::quiet_NaN()) == 0.0);
    CHECK(timed_rotation_degrees(3.0, std::numeric_limits<double>::infinity()) == 0.0);
    const TimedRotate spin{4.0, {0, 1, 0}};
    CHECK(near(apply(op_matrix(spin, 1.0), {1, 0, 0}), {0, 0, -1}));
    CHECK(near(apply(op_matrix(spin, 1.0 + 4.0 * 1000), {1, 0, 0}), {0, 0, -1}, 1e-4F));
    CHECK(is_animated(TransformOp{spin}));
    CHECK_FALSE(is_animated(TransformOp{Rotate{}}));
}

TEST_CASE("transform: an aligned curve translate moves to the curve and turns X along it") {
    const CurveTranslate curve{8.0, true, {{0, 0, 4}, {4, 0, 0}, {0, 0, -4}, {-4, 0, 0}}};
    const glm::mat4 m = op_matrix(curve, 2.0); // a quarter lap: at P1 = (4, 0, 0)
    CHECK(near(glm::vec3(m[3]), {4, 0, 0}));
    // The tangent at P1 is (P2 - P0) / 2 = (0, 0, -4): X points along -Z.
    CHECK(near(glm::vec3(m[0]), {0, 0, -1}));
    CHECK(near(glm::vec3(m[1]), {0, 1, 0}));
    CHECK(glm::determinant(glm::mat3(m)) == doctest::Approx(1.0));
    const CurveTranslate unaligned{8.0, false, curve.points};
    CHECK(glm::mat3(op_matrix(unaligned, 2.0)) == glm::mat3(1.0F));
}
