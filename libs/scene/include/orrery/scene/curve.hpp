#pragma once
// Closed Catmull-Rom loops (tension 1/2), as the course's timed <translate> uses them, and the
// "align" frames: the deterministic one (from a fixed up vector) and the course engine's carried
// one (from the previous frame's Y). Pure functions: no state; the carried frame replays its
// history within the lap.
//
// A loop of N ≥ 4 points has N segments. The global parameter g (one unit per lap) selects segment
// i = floor(frac(g)·N) and local parameter u = frac(g)·N − i in [0, 1); segment i runs from P[i] to
// P[i+1 mod N] using P[i−1 mod N], P[i], P[i+1 mod N], P[i+2 mod N]:
//   p(u) = [u³ u² u 1] · M · [P0 P1 P2 P3]ᵀ,
//   M = [[-0.5, 1.5, -1.5, 0.5], [1, -2.5, 2, -0.5], [-0.5, 0, 0.5, 0], [0, 1, 0, 0]].

#include <cstddef>
#include <cstdint>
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

/// How `align` orients an object along its curve.
enum class AlignRule : std::uint8_t {
    /// align_basis(): from world +Y at every instant (the default).
    FixedUp,
    /// The course's reference engine: Z = normalize(X × Y_prev), Y = normalize(Z × X), with
    /// Y_prev the Y of the frame drawn before (carried_align_basis()). The course look uses it.
    CarriedUp,
};

/// The align rule and, for AlignRule::CarriedUp, how often the course's engine drew a frame.
struct AlignOptions {
    AlignRule rule = AlignRule::FixedUp;
    /// Seconds between two frames drawn (> 0): 1/60, a 60 Hz display. The course's engine
    /// redrew as fast as it could; the frame rate changes its orientation by well under a degree
    /// (tests/scene/test_curve.cpp).
    double frame_seconds = 1.0 / 60.0;
};

/// The most frames per lap carried_align_basis() replays: a lap's cost stays bounded.
inline constexpr std::uint32_t carried_align_max_frames = 4096;

/// One frame of the course's carried rule: X = normalize(tangent), Z = normalize(X × previous_y),
/// Y = normalize(Z × X), as columns X, Y, Z. align_basis(tangent) when the tangent is zero, or
/// parallel (align_parallel_tolerance) to previous_y.
[[nodiscard]] glm::mat3 align_basis_after(glm::vec3 tangent, glm::vec3 previous_y) noexcept;

/// Frames per lap for a loop of period_seconds drawn every frame_seconds: round(period /
/// frame), at least 1 and at most carried_align_max_frames (and 1 for non-positive or non-finite
/// arguments).
[[nodiscard]] std::uint32_t carried_align_frames(double period_seconds,
                                                 double frame_seconds) noexcept;

/// The course's carried align frame at global parameter `laps` of the loop through `points`,
/// as if frames had been drawn at laps L + k / frames_per_lap (L = floor(laps), k = 0, 1, ...)
/// up to `laps` and at `laps` itself: Y_prev is world +Y at each lap's start and is carried
/// through every frame drawn since (align_basis_after()). Restarting each lap keeps the cost
/// bounded (at most frames_per_lap steps) and the animation periodic; the course's engine
/// carried Y_prev from its start instead, which differs by its per-frame rounding of the turn
/// only (about 0.3 degrees per lap at 60 frames/s for test_3_1's curve). A non-finite `laps`
/// counts as 0. Preconditions: points.size() >= 4, frames_per_lap >= 1.
[[nodiscard]] glm::mat3 carried_align_basis(std::span<const glm::vec3> points, double laps,
                                            std::uint32_t frames_per_lap);

} // namespace orrery::scene
