#pragma once
// The transforms of a <group>, and the pure functions that turn them into matrices at time t.
// Conventions: angles in degrees, time in seconds, right-handed coordinates, column vectors
// (v' = M·v), matrices as GLM stores them (column-major).

#include <span>
#include <variant>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <orrery/scene/curve.hpp>

namespace orrery::scene {

/// `<translate x y z/>`: a constant offset.
struct Translate {
    glm::vec3 offset{0.0F};
    friend bool operator==(const Translate&, const Translate&) = default;
};

/// `<rotate angle x y z/>`: a constant rotation of `angle_degrees` about `axis` (unit length),
/// counter-clockwise when the axis points at the viewer (glRotatef).
struct Rotate {
    float angle_degrees = 0.0F;
    glm::vec3 axis{0.0F, 1.0F, 0.0F};
    friend bool operator==(const Rotate&, const Rotate&) = default;
};

/// `<scale x y z/>`: a non-uniform scale along the local axes.
struct Scale {
    glm::vec3 factors{1.0F};
    friend bool operator==(const Scale&, const Scale&) = default;
};

/// `<rotate time x y z/>`: one full positive turn about `axis` (unit length) every
/// `period_seconds` (> 0); the angle at t is 360·frac(t / period) degrees.
struct TimedRotate {
    double period_seconds = 1.0;
    glm::vec3 axis{0.0F, 1.0F, 0.0F};
    friend bool operator==(const TimedRotate&, const TimedRotate&) = default;
};

/// `<translate time align> <point/>×N </translate>`: a closed Catmull-Rom loop through the N ≥ 4
/// points, traversed once every `period_seconds` (> 0). With `align`, the object's X axis follows
/// the curve's tangent (align_basis() or carried_align_basis() in curve.hpp, as
/// AlignOptions choose).
struct CurveTranslate {
    double period_seconds = 1.0;
    bool align = false;
    std::vector<glm::vec3> points;
    friend bool operator==(const CurveTranslate&, const CurveTranslate&) = default;
};

/// One element of a `<transform>`.
using TransformOp = std::variant<Translate, Rotate, Scale, TimedRotate, CurveTranslate>;

/// True for the operations that depend on time (TimedRotate, CurveTranslate).
[[nodiscard]] bool is_animated(const TransformOp& op) noexcept;

/// The translation matrix by `offset`.
[[nodiscard]] glm::mat4 translation_matrix(glm::vec3 offset) noexcept;
/// The rotation by `angle_degrees` about `axis`; precondition: axis has unit length.
[[nodiscard]] glm::mat4 rotation_matrix(double angle_degrees, glm::vec3 axis) noexcept;
/// The scale matrix with `factors` on the diagonal.
[[nodiscard]] glm::mat4 scale_matrix(glm::vec3 factors) noexcept;

/// The angle of a timed rotation at time t: 360·frac(t / period) in [0, 360), for any real t
/// (negative t runs the turn backwards in time); 0 for a non-finite t. Precondition:
/// period_seconds > 0.
[[nodiscard]] double timed_rotation_degrees(double period_seconds, double t);

/// The matrix of one operation at time t (static operations ignore t); an aligned curve is
/// oriented by `align`'s rule.
[[nodiscard]] glm::mat4 op_matrix(const TransformOp& op, double t, const AlignOptions& align = {});

/// The matrix of a `<transform>` at time t: M = T1·T2·…·Tn in document order, so the last listed
/// operation acts on the vertices first (the course's OpenGL call order). Identity when empty.
[[nodiscard]] glm::mat4 compose(std::span<const TransformOp> ops, double t);

} // namespace orrery::scene
