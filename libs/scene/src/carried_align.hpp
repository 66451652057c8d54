#pragma once
// The replay behind carried_align_basis(), shared with the evaluation plan (which takes the
// tangent from its segment polynomials instead of the points).

#include <cmath>
#include <cstdint>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <orrery/scene/curve.hpp>

namespace orrery::scene::detail {

/// `tangent(laps)` gives the loop's derivative at global parameter laps. No allocation.
template <class Tangent>
glm::mat3 carried_align(const Tangent& tangent, double laps, std::uint32_t frames_per_lap) {
    if (!std::isfinite(laps)) {
        laps = 0.0;
    }
    const double lap_start = std::floor(laps);
    const double frames = static_cast<double>(frames_per_lap);
    // The frames drawn so far this lap: k / frames <= laps - lap_start, k < frames_per_lap.
    double drawn = std::floor((laps - lap_start) * frames);
    if (!(drawn < frames)) {
        drawn = frames - 1.0;
    }
    glm::vec3 y = align_reference_up;
    const auto last = static_cast<std::uint32_t>(drawn < 0.0 ? 0.0 : drawn);
    for (std::uint32_t k = 0; k <= last; ++k) {
        y = align_basis_after(tangent(lap_start + static_cast<double>(k) / frames), y)[1];
    }
    return align_basis_after(tangent(laps), y);
}

} // namespace orrery::scene::detail
