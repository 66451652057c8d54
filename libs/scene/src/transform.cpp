#include <orrery/scene/transform.hpp>

#include <cmath>
#include <numbers>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>

#include <orrery/scene/curve.hpp>

namespace orrery::scene {

bool is_animated(const TransformOp& op) noexcept {
    return std::holds_alternative<TimedRotate>(op) || std::holds_alternative<CurveTranslate>(op);
}

glm::mat4 translation_matrix(glm::vec3 offset) noexcept {
    return glm::translate(glm::mat4(1.0F), offset);
}

glm::mat4 rotation_matrix(double angle_degrees, glm::vec3 axis) noexcept {
    // Reduce in double before narrowing, so large angles keep their precision.
    const double reduced = std::fmod(angle_degrees, 360.0);
    return glm::rotate(glm::mat4(1.0F), static_cast<float>(reduced * (std::numbers::pi / 180.0)),
                       axis);
}

glm::mat4 scale_matrix(glm::vec3 factors) noexcept {
    return glm::scale(glm::mat4(1.0F), factors);
}

double timed_rotation_degrees(double period_seconds, double t) {
    const double laps = t / period_seconds;
    double fraction = laps - std::floor(laps);
    if (!(fraction < 1.0)) { // rounds up to 1 for tiny negative laps; NaN for a non-finite t
        fraction = 0.0;
    }
    return 360.0 * fraction;
}

glm::mat4 op_matrix(const TransformOp& op, double t, const AlignOptions& align) {
    return std::visit(
        [t, &align](const auto& o) -> glm::mat4 {
            using T = std::decay_t<decltype(o)>;
            if constexpr (std::is_same_v<T, Translate>) {
                return translation_matrix(o.offset);
            } else if constexpr (std::is_same_v<T, Rotate>) {
                return rotation_matrix(o.angle_degrees, o.axis);
            } else if constexpr (std::is_same_v<T, Scale>) {
                return scale_matrix(o.factors);
            } else if constexpr (std::is_same_v<T, TimedRotate>) {
                return rotation_matrix(timed_rotation_degrees(o.period_seconds, t), o.axis);
            } else {
                const double laps = t / o.period_seconds;
                const CurveSample s = catmull_rom_loop(o.points, laps);
                glm::mat4 m = translation_matrix(s.position);
                if (o.align) {
                    const glm::mat3 basis =
                        align.rule == AlignRule::CarriedUp
                            ? carried_align_basis(
                                  o.points, laps,
                                  carried_align_frames(o.period_seconds, align.frame_seconds))
                            : align_basis(s.derivative);
                    m = m * glm::mat4(basis);
                }
                return m;
            }
        },
        op);
}

glm::mat4 compose(std::span<const TransformOp> ops, double t) {
    glm::mat4 m(1.0F);
    for (const TransformOp& op : ops) {
        m = m * op_matrix(op, t);
    }
    return m;
}

} // namespace orrery::scene
