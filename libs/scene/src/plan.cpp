#include <orrery/scene/plan.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <variant>

#include <glm/geometric.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/scene/curve.hpp>
#include <orrery/scene/transform.hpp>

#include "carried_align.hpp"

namespace orrery::scene {

namespace {

// The matrices below are built and multiplied so that they round exactly as GLM's functions and
// operator* do on these operands (same terms, same order, less the terms that are zero for an
// affine right-hand side): the frame then differs from evaluate()'s only where the plan
// multiplies in another order and where it evaluates a curve from its polynomial (loop_at()).

// rotation_matrix(): glm::rotate(mat4(1), angle, axis), with `axis` already normalised (glm
// normalises it on every call).
glm::mat4 rotation(float angle_radians, glm::vec3 axis) {
    const float c = std::cos(angle_radians);
    const float s = std::sin(angle_radians);
    const glm::vec3 temp = (1.0F - c) * axis;
    glm::mat4 r(1.0F);
    r[0][0] = c + temp[0] * axis[0];
    r[0][1] = temp[0] * axis[1] + s * axis[2];
    r[0][2] = temp[0] * axis[2] - s * axis[1];
    r[1][0] = temp[1] * axis[0] - s * axis[2];
    r[1][1] = c + temp[1] * axis[1];
    r[1][2] = temp[1] * axis[2] + s * axis[0];
    r[2][0] = temp[2] * axis[0] + s * axis[1];
    r[2][1] = temp[2] * axis[1] - s * axis[0];
    r[2][2] = c + temp[2] * axis[2];
    return r;
}

// a * b for an affine b (bottom row 0 0 0 1, as every transform's matrix is).
glm::mat4 times_affine(const glm::mat4& a, const glm::mat4& b) {
    glm::mat4 r;
    r[0] = a[0] * b[0][0] + a[1] * b[0][1] + a[2] * b[0][2];
    r[1] = a[0] * b[1][0] + a[1] * b[1][1] + a[2] * b[1][2];
    r[2] = a[0] * b[2][0] + a[1] * b[2][1] + a[2] * b[2][2];
    r[3] = a[0] * b[3][0] + a[1] * b[3][1] + a[2] * b[3][2] + a[3];
    return r;
}

// The loop at `laps` from its segments' polynomials (see segment_coefficients_): the value of
// catmull_rom_loop() to float rounding, in Horner form: a third of the arithmetic of blending
// the four points with the basis weights, and no modular indexing.
CurveSample loop_at(const glm::vec3* coefficients, std::uint32_t count, double laps) {
    const LoopLocation at = loop_location(count, laps);
    const glm::vec3* q = coefficients + 6 * at.segment;
    const float u = at.u;
    return {((q[0] * u + q[1]) * u + q[2]) * u + q[3], (q[4] * u + q[5]) * u + q[2]};
}

// align_basis() for n tangents at once, in separate x, y, z arrays (t[0..2]) into the nine
// components of the bases (b[column * 3 + row]): the same operations in the same order, so the
// same bits, but without branches (both references' crosses are computed and one is selected):
// the square roots and divisions per basis are the evaluation's longest latencies, and with no
// branch to predict (and none per call) the processor overlaps those of consecutive tangents.
// (GCC 12 does not vectorise this loop; measured 0.67 -> 0.48 ms for 10 000 aligned curves.)
void align_bases(std::size_t n, const std::array<float*, 3>& t, const std::array<float*, 9>& b) {
    constexpr glm::vec3 up = align_reference_up;
    constexpr glm::vec3 fallback = align_fallback_up;
    const float* tx = t[0];
    const float* ty = t[1];
    const float* tz = t[2];
    float* b0 = b[0];
    float* b1 = b[1];
    float* b2 = b[2];
    float* b3 = b[3];
    float* b4 = b[4];
    float* b5 = b[5];
    float* b6 = b[6];
    float* b7 = b[7];
    float* b8 = b[8];
    // GLM's operations spelled out on floats (dot: (x + y) + z of the products; cross(a, b) =
    // (a.y b.z - b.y a.z, a.z b.x - b.z a.x, a.x b.y - b.x a.y)), R = (0, 1, 0), F = (0, 0, 1):
    // the products with R's and F's zeros stay, as in align_basis() (they make NaN of an Inf).
    static_assert(up == glm::vec3(0.0F, 1.0F, 0.0F) && fallback == glm::vec3(0.0F, 0.0F, 1.0F));
    for (std::size_t i = 0; i < n; ++i) {
        const float length = std::sqrt((tx[i] * tx[i] + ty[i] * ty[i]) + tz[i] * tz[i]);
        const float x0 = tx[i] / length;
        const float x1 = ty[i] / length;
        const float x2 = tz[i] / length;
        // X x R and X x F.
        const float u0 = x1 * 0.0F - 1.0F * x2;
        const float u1 = x2 * 0.0F - 0.0F * x0;
        const float u2 = x0 * 1.0F - 0.0F * x1;
        const float f0 = x1 * 1.0F - 0.0F * x2;
        const float f1 = x2 * 0.0F - 1.0F * x0;
        const float f2 = x0 * 0.0F - 0.0F * x1;
        const float u_length = std::sqrt((u0 * u0 + u1 * u1) + u2 * u2);
        const float f_length = std::sqrt((f0 * f0 + f1 * f1) + f2 * f2);
        // Every operation unconditional, then selects (a conditional one would not be
        // if-converted).
        const bool parallel = u_length < align_parallel_tolerance;
        const float inverse = 1.0F / (parallel ? f_length : u_length);
        const float z0 = (parallel ? f0 : u0) * inverse;
        const float z1 = (parallel ? f1 : u1) * inverse;
        const float z2 = (parallel ? f2 : u2) * inverse;
        // Y = Z x X.
        const float y0 = z1 * x2 - x1 * z2;
        const float y1 = z2 * x0 - x2 * z0;
        const float y2 = z0 * x1 - x0 * z1;
        // A zero or non-finite tangent: the identity (NaN fails both comparisons).
        const bool usable = (length > 0.0F) & (length <= std::numeric_limits<float>::max());
        b0[i] = usable ? x0 : 1.0F;
        b1[i] = usable ? x1 : 0.0F;
        b2[i] = usable ? x2 : 0.0F;
        b3[i] = usable ? y0 : 0.0F;
        b4[i] = usable ? y1 : 1.0F;
        b5[i] = usable ? y2 : 0.0F;
        b6[i] = usable ? z0 : 0.0F;
        b7[i] = usable ? z1 : 0.0F;
        b8[i] = usable ? z2 : 1.0F;
    }
}

double sample_laps(std::uint32_t k, std::uint32_t samples) {
    return static_cast<double>(k) / static_cast<double>(samples);
}

} // namespace

EvaluationPlan::EvaluationPlan(const Scene& scene, const EvaluateOptions& options)
    : node_count_(scene.nodes.size()), op_count_(scene.ops.size()),
      instance_count_(scene.instances.size()) {
    const bool paths = options.curves && options.curve_samples > 0;
    path_samples_ = paths ? options.curve_samples : 0;
    nodes_.resize(scene.nodes.size());
    const auto index = [](std::size_t i) { return static_cast<std::uint32_t>(i); };
    const auto keep = [&](const glm::mat4& m) {
        if (m == glm::mat4(1.0F)) {
            return none; // multiplying by the identity is exact: skip it
        }
        matrices_.push_back(m);
        return index(matrices_.size() - 1);
    };

    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const Node& node = scene.nodes[i];
        PlannedNode& planned = nodes_[i];
        const std::span<const TransformOp> ops = scene.ops_of(node);
        const bool parent_constant = node.parent == no_parent || nodes_[node.parent].constant;
        draw_count_ += node.instance_count;
        if (parent_constant && std::none_of(ops.begin(), ops.end(), is_animated)) {
            // The world matrix, rounded exactly as evaluate() rounds it (same products, same
            // order), so a static scene's frame is bit-identical.
            glm::mat4 m =
                node.parent == no_parent ? glm::mat4(1.0F) : matrices_[nodes_[node.parent].matrix];
            for (const TransformOp& op : ops) {
                m = m * op_matrix(op, 0.0);
            }
            matrices_.push_back(m);
            planned.matrix = index(matrices_.size() - 1);
            planned.constant = true;
            ++constant_count_;
            continue;
        }
        planned.first_step = index(steps_.size());
        glm::mat4 run(1.0F);
        bool first_run = true;
        const auto close_run = [&] {
            const std::uint32_t at = keep(run);
            (first_run ? planned.matrix : steps_.back().after) = at;
            first_run = false;
            run = glm::mat4(1.0F);
        };
        for (std::size_t k = 0; k < ops.size(); ++k) {
            const TransformOp& op = ops[k];
            if (!is_animated(op)) {
                run = run * op_matrix(op, 0.0);
                continue;
            }
            close_run();
            Step step;
            if (const auto* spin = std::get_if<TimedRotate>(&op)) {
                step.kind = Step::Kind::TimedRotate;
                step.period_seconds = spin->period_seconds;
                step.axis = glm::normalize(spin->axis);
            } else {
                const auto& curve = std::get<CurveTranslate>(op);
                if (curve.points.size() < 4) { // catmull_rom_loop()'s precondition, checked once
                    (void)catmull_rom_loop(curve.points, 0.0);
                }
                step.kind = curve.align ? Step::Kind::AlignedCurve : Step::Kind::Curve;
                step.period_seconds = curve.period_seconds;
                step.laps_per_second = 1.0 / curve.period_seconds;
                const std::size_t n = curve.points.size();
                step.point_count = index(n);
                step.first_coefficient = index(segment_coefficients_.size());
                for (std::size_t g = 0; g < n; ++g) {
                    // p(u) = [u³ u² u 1] · M · [P0 P1 P2 P3]ᵀ (curve.hpp) as a cubic in u, its
                    // coefficients computed in double.
                    const glm::dvec3 p0(curve.points[(g + n - 1) % n]);
                    const glm::dvec3 p1(curve.points[g]);
                    const glm::dvec3 p2(curve.points[(g + 1) % n]);
                    const glm::dvec3 p3(curve.points[(g + 2) % n]);
                    const glm::dvec3 a = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
                    const glm::dvec3 b = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
                    const glm::dvec3 c = 0.5 * (p2 - p0);
                    for (const glm::dvec3& q : {a, b, c, p1, 3.0 * a, 2.0 * b}) {
                        segment_coefficients_.emplace_back(q);
                    }
                }
                step.path_first = index(path_points_.size());
                ++curve_count_;
                for (std::uint32_t s = 0; s < path_samples_; ++s) {
                    path_points_.push_back(
                        catmull_rom_loop(curve.points, sample_laps(s, path_samples_)).position);
                }
            }
            steps_.push_back(step);
        }
        close_run();
        planned.step_count = index(steps_.size()) - planned.first_step;
    }
}

void EvaluationPlan::check(const Scene& scene) const {
    if (scene.nodes.size() != node_count_ || scene.ops.size() != op_count_ ||
        scene.instances.size() != instance_count_) {
        throw PreconditionError(fmt::format(
            "scene::evaluate_into(): the plan was made for a scene of {} nodes, {} operations and "
            "{} instances, got {}, {} and {}",
            node_count_, op_count_, instance_count_, scene.nodes.size(), scene.ops.size(),
            scene.instances.size()));
    }
}

glm::mat3 EvaluationPlan::carried_basis(const Step& step, double laps,
                                        const AlignOptions& align) const {
    const glm::vec3* segments = segment_coefficients_.data() + step.first_coefficient;
    return detail::carried_align(
        [segments, &step](double at) { return loop_at(segments, step.point_count, at).derivative; },
        laps, carried_align_frames(step.period_seconds, align.frame_seconds));
}

void EvaluationPlan::evaluate_nodes(const Scene& scene, double t, Frame& out,
                                    const EvaluateOptions& options) const {
    const bool paths = options.curves && options.curve_samples > 0;
    const bool planned_paths = paths && options.curve_samples == path_samples_;
    const std::uint32_t samples = paths ? options.curve_samples : 0;
    // Every element below is overwritten, so sizing (not clearing) keeps the buffers and skips
    // re-initialising them.
    out.node_world.resize(node_count_);
    out.draws.resize(draw_count_);
    out.curves.resize(paths ? curve_count_ : 0);
    out.curve_points.resize(std::size_t{samples} * (paths ? curve_count_ : 0));

    // First every timed operation's matrix at t, times the static run after it. They depend on t
    // alone, not on each other: in one loop the processor overlaps their long chains of
    // dependent operations (a division, floor, sin and cos or three square roots each), which it
    // cannot do while each node waits for its parent. Scratch per thread, kept between frames.
    // Aligned curves first sample their polynomials, then their bases are made all at once
    // (align_bases(): no branches, so independent square roots and divisions overlap), their
    // positions waiting in `local`'s translation column.
    thread_local std::vector<glm::mat4> local;
    thread_local std::vector<std::uint32_t> aligned; // step indices
    thread_local std::vector<float> scratch;
    const std::size_t n = steps_.size();
    local.resize(n);
    aligned.clear();
    // At most n aligned steps: tangents as three arrays (x, y, z), then the nine basis arrays.
    scratch.resize(12 * n);
    float* const base = scratch.data();
    const std::array<float*, 3> tangent{base, base + n, base + 2 * n};
    std::array<float*, 9> basis{};
    for (std::size_t c = 0; c < 9; ++c) {
        basis[c] = base + (3 + c) * n;
    }
    const auto finish = [this](std::size_t k, const glm::mat4& m) {
        const Step& step = steps_[k];
        local[k] = step.after == none ? m : times_affine(m, matrices_[step.after]);
    };
    for (std::size_t k = 0; k < n; ++k) {
        const Step& step = steps_[k];
        if (step.kind == Step::Kind::TimedRotate) {
            const double degrees = timed_rotation_degrees(step.period_seconds, t);
            finish(k,
                   rotation(static_cast<float>(degrees * (std::numbers::pi / 180.0)), step.axis));
            continue;
        }
        const CurveSample at = loop_at(segment_coefficients_.data() + step.first_coefficient,
                                       step.point_count, t * step.laps_per_second);
        glm::mat4 m(1.0F);
        m[3] = glm::vec4(at.position, 1.0F);
        if (step.kind == Step::Kind::Curve) {
            finish(k, m);
            continue;
        }
        if (options.align.rule == AlignRule::CarriedUp) {
            // The course engine's frame-to-frame rule replays its own frames (carried_basis()).
            const glm::mat3 b = carried_basis(step, t * step.laps_per_second, options.align);
            for (int c = 0; c < 3; ++c) {
                m[c] = glm::vec4(b[c], 0.0F);
            }
            finish(k, m);
            continue;
        }
        const std::size_t j = aligned.size();
        aligned.push_back(static_cast<std::uint32_t>(k));
        local[k] = m;
        tangent[0][j] = at.derivative.x;
        tangent[1][j] = at.derivative.y;
        tangent[2][j] = at.derivative.z;
    }
    const std::size_t count = aligned.size();
    align_bases(count, tangent, basis);
    for (std::size_t j = 0; j < count; ++j) {
        glm::mat4 m = local[aligned[j]];
        m[0] = glm::vec4(basis[0][j], basis[1][j], basis[2][j], 0.0F);
        m[1] = glm::vec4(basis[3][j], basis[4][j], basis[5][j], 0.0F);
        m[2] = glm::vec4(basis[6][j], basis[7][j], basis[8][j], 0.0F);
        finish(aligned[j], m);
    }

    Draw* draw = out.draws.data();
    CurvePath* path = out.curves.data();
    glm::vec3* point = out.curve_points.data();
    std::uint32_t point_index = 0;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const PlannedNode& planned = nodes_[i];
        const Node& node = scene.nodes[i];
        glm::mat4 m;
        if (planned.constant) {
            m = matrices_[planned.matrix];
        } else {
            m = node.parent == no_parent ? glm::mat4(1.0F) : out.node_world[node.parent];
            if (planned.matrix != none) {
                m = times_affine(m, matrices_[planned.matrix]);
            }
            for (std::uint32_t k = planned.first_step; k < planned.first_step + planned.step_count;
                 ++k) {
                const Step& step = steps_[k];
                if (paths && step.kind != Step::Kind::TimedRotate) {
                    *path++ = CurvePath{static_cast<std::uint32_t>(i), point_index, samples};
                    point_index += samples;
                    // The loop's local samples into world space: glm::vec3(m * vec4(p, 1)),
                    // which GLM sums pairwise, with the columns held in registers.
                    const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]), c3(m[3]);
                    const auto place = [&](glm::vec3 p) {
                        return (c0 * p.x + c1 * p.y) + (c2 * p.z + c3);
                    };
                    if (planned_paths) {
                        const glm::vec3* sample = path_points_.data() + step.path_first;
                        for (std::uint32_t s = 0; s < samples; ++s) {
                            point[s] = place(sample[s]);
                        }
                    } else {
                        const glm::vec3* segments =
                            segment_coefficients_.data() + step.first_coefficient;
                        for (std::uint32_t s = 0; s < samples; ++s) {
                            point[s] =
                                place(loop_at(segments, step.point_count, sample_laps(s, samples))
                                          .position);
                        }
                    }
                    point += samples;
                }
                m = times_affine(m, local[k]);
            }
        }
        out.node_world[i] = m;
        for (std::uint32_t k = 0; k < node.instance_count; ++k) {
            const std::uint32_t at = node.first_instance + k;
            const ModelInstance& instance = scene.instances[at];
            draw->model = instance.model;
            draw->texture = instance.texture;
            draw->world = m;
            draw->material = instance.material;
            draw->color_given = instance.color_given;
            draw->node = static_cast<std::uint32_t>(i);
            draw->instance = at;
            ++draw;
        }
    }
}

} // namespace orrery::scene
