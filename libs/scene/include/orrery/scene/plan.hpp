#pragma once
// Evaluating one scene at many instants: the work that does not depend on time, done once.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>

namespace orrery::scene {

class EvaluationPlan;

/// As evaluate_into(scene, t, out, options), with the time-independent work taken from `plan`:
/// for render loops. The frame is the same up to float rounding (the plan multiplies runs of
/// static operations together first, so products associate differently, evaluates each curve
/// segment as a polynomial in Horner form and a loop's laps as t · (1 / period); static chains from
/// the top group are bit-identical; tests/scene/test_plan.cpp bounds the difference). Still pure:
/// the frame depends on the scene, the plan made from it and t alone, never on what `out` held.
/// Throws orrery::PreconditionError when `plan` was not made from a scene of this shape (node,
/// operation and instance counts).
void evaluate_into(const Scene& scene, const EvaluationPlan& plan, double t, Frame& out,
                   const EvaluateOptions& options = {});

/// The time-independent part of evaluating a Scene, computed once (after loading it) so that a
/// frame pays only for what moves:
/// - each run of static operations of a <transform> (translate, rotate, scale between the timed
///   ones) multiplied into one matrix;
/// - the world matrix of every node whose transform, and every ancestor's, is static: such a node
///   costs a copy per frame;
/// - each curve segment's cubic polynomial, and each curve's loop sampled once in the curve's own
///   space (EvaluateOptions::curve_samples points), so drawing the paths costs one affine
///   transform per point per frame.
/// A plan is a value and keeps no reference to the scene; it stays valid for copies of the scene
/// but not after the scene is edited (make a new one then).
class EvaluationPlan {
public:
    /// The plan of the empty scene (no nodes).
    EvaluationPlan() = default;
    /// The plan for `scene`. Of `options` only `curves` and `curve_samples` matter: paths are
    /// sampled ahead for that count when `curves` is set; evaluating with another count samples
    /// them per frame instead (correct, but slow).
    explicit EvaluationPlan(const Scene& scene, const EvaluateOptions& options = {});

    /// Nodes whose world matrix is the same at every t.
    [[nodiscard]] std::size_t constant_nodes() const noexcept { return constant_count_; }

private:
    friend void evaluate_into(const Scene&, const EvaluationPlan&, double, Frame&,
                              const EvaluateOptions&);
    void check(const Scene& scene) const;
    void evaluate_nodes(const Scene& scene, double t, Frame& out,
                        const EvaluateOptions& options) const;
    struct Step;
    /// AlignRule::CarriedUp's frame for an aligned curve step (carried_align_basis()).
    [[nodiscard]] glm::mat3 carried_basis(const Step& step, double laps,
                                          const AlignOptions& align) const;

    static constexpr std::uint32_t none = 0xFFFFFFFFU;

    /// One timed operation of a node, followed by the product of the static run after it.
    struct Step {
        enum class Kind : std::uint8_t { TimedRotate, Curve, AlignedCurve } kind{};
        std::uint32_t after = none; ///< matrices_ index of the static run after it; none = I
        std::uint32_t first_coefficient = 0; ///< curves: segment i at segment_coefficients_[+6 i]
        std::uint32_t point_count = 0;       ///< curves: N points, N segments
        std::uint32_t path_first = 0; ///< curves: local samples at path_points_[path_first, +n)
        double period_seconds = 1.0;
        double laps_per_second = 1.0;     ///< curves: 1 / period_seconds
        glm::vec3 axis{0.0F, 1.0F, 0.0F}; ///< TimedRotate: normalised once here
    };
    struct PlannedNode {
        std::uint32_t first_step = 0; ///< steps_[first_step, +step_count)
        std::uint32_t step_count = 0;
        /// Constant node: matrices_ index of its world matrix. Otherwise the static run before the
        /// first timed operation (none = identity).
        std::uint32_t matrix = none;
        bool constant = false;
    };

    std::size_t node_count_ = 0;
    std::size_t op_count_ = 0;
    std::size_t instance_count_ = 0;
    std::size_t constant_count_ = 0;
    std::size_t draw_count_ = 0;
    std::uint32_t curve_count_ = 0;  ///< timed translates, for Frame::curves
    std::uint32_t path_samples_ = 0; ///< samples per loop in path_points_; 0 = none planned
    std::vector<PlannedNode> nodes_; ///< one per Scene::nodes entry
    std::vector<Step> steps_;
    std::vector<glm::mat4> matrices_; ///< static runs and constant world matrices
    /// Per curve segment, the cubic p(u) = ((a u + b) u + c) u + d as a, b, c, d, 3a, 2b (the
    /// last two for p'(u) = (3a u + 2b) u + c).
    std::vector<glm::vec3> segment_coefficients_;
    std::vector<glm::vec3> path_points_;
};

} // namespace orrery::scene
