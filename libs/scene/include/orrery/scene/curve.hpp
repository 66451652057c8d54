#pragma once
// Closed Catmull-Rom loops (tension 1/2), as the course's timed <translate> uses them, and the
// deterministic "align" frame. Pure functions: no state, no history.
//
// A loop of N ≥ 4 points has N segments. The global parameter g (one unit per lap) selects segment
// i = floor(frac(g)·N) and local parameter u = frac(g)·N − i in [0, 1); segment i runs from P[i] to
// P[i+1 mod N] using P[i−1 mod N], P[i], P[i+1 mod N], P[i+2 mod N]:
//   p(u) = [u³ u² u 1] · M · [P0 P1 P2 P3]ᵀ,
//   M = [[-0.5, 1.5, -1.5, 0.5], [1, -2.5, 2, -0.5], [-0.5, 0, 0.5, 0], [0, 1, 0, 0]].

#include <cstddef>
#include <span>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace orrery::scene {

/// The fixed reference up vector of the align frame: world +Y.
inline constexpr glm::vec3 align_reference_up{0.0F, 1.0F, 0.0F};
/// The reference used instead when the tangent is (within align_parallel_tolerance) parallel to
/// align_reference_up: world +Z.
inline constexpr glm::vec3 align_fallback_up{0.0F, 0.0F, 1.0F};
/// |normalize(tangent) × up| below this counts as parallel.
inline constexpr float align_parallel_tolerance = 1e-6F;

/// The point of one Catmull-Rom segment at local parameter u in [0, 1]: P1 at u = 0, P2 at u = 1.
[[nodiscard]] glm::vec3 catmull_rom_point(const glm::vec3& p0, const glm::vec3& p1,
                                          const glm::vec3& p2, const glm::vec3& p3,
                                          float u) noexcept;
/// The derivative dp/du of the same segment.
[[nodiscard]] glm::vec3 catmull_rom_derivative(const glm::vec3& p0, const glm::vec3& p1,
                                               const glm::vec3& p2, const glm::vec3& p3,
                                               float u) noexcept;

/// Where global parameter `laps` falls on a loop of `point_count` segments.
struct LoopLocation {
    std::size_t segment = 0; ///< in [0, point_count)
    float u = 0.0F;          ///< in [0, 1)
};
/// Segment and local parameter for any real `laps` (wraps; negative values run backwards).
/// Precondition: point_count >= 1.
[[nodiscard]] LoopLocation loop_location(std::size_t point_count, double laps);

/// A point on the loop with its derivative.
struct CurveSample {
    glm::vec3 position{0.0F};
    glm::vec3 derivative{0.0F}; ///< dp/du of the current segment; dp/dlaps = N · derivative
};
/// The closed loop through `points` at global parameter `laps` (one unit per lap).
/// Precondition: points.size() >= 4 (throws orrery::PreconditionError otherwise).
[[nodiscard]] CurveSample catmull_rom_loop(std::span<const glm::vec3> points, double laps);

/// The deterministic align frame for a tangent, as the columns X, Y, Z of a rotation matrix:
///   X = normalize(tangent), Z = normalize(X × R), Y = Z × X,
/// with R = align_reference_up, or align_fallback_up when X is parallel to it. The result is
/// orthonormal and right-handed (det = +1). A zero (or non-finite) tangent gives the identity.
[[nodiscard]] glm::mat3 align_basis(glm::vec3 tangent) noexcept;

} // namespace orrery::scene
