#include <orrery/scene/curve.hpp>

#include <fmt/format.h>

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include <orrery/geometry/result.hpp>

#include "carried_align.hpp"

namespace orrery::scene {

glm::vec3 catmull_rom_point(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                            const glm::vec3& p3, float u) noexcept {
    // [u³ u² u 1] · M, expanded per control point (the weights sum to 1).
    const float u2 = u * u;
    const float u3 = u2 * u;
    const float w0 = -0.5F * u3 + u2 - 0.5F * u;
    const float w1 = 1.5F * u3 - 2.5F * u2 + 1.0F;
    const float w2 = -1.5F * u3 + 2.0F * u2 + 0.5F * u;
    const float w3 = 0.5F * u3 - 0.5F * u2;
    return w0 * p0 + w1 * p1 + w2 * p2 + w3 * p3;
}

glm::vec3 catmull_rom_derivative(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                                 const glm::vec3& p3, float u) noexcept {
    // [3u² 2u 1 0] · M.
    const float u2 = u * u;
    const float w0 = -1.5F * u2 + 2.0F * u - 0.5F;
    const float w1 = 4.5F * u2 - 5.0F * u;
    const float w2 = -4.5F * u2 + 4.0F * u + 0.5F;
    const float w3 = 1.5F * u2 - u;
    return w0 * p0 + w1 * p1 + w2 * p2 + w3 * p3;
}

LoopLocation loop_location(std::size_t point_count, double laps) {
    if (point_count == 0) {
        throw PreconditionError("scene::loop_location(): expected point_count >= 1, got 0");
    }
    double fraction = laps - std::floor(laps);
    if (!(fraction < 1.0)) { // rounding (tiny negative laps) or a non-finite input
        fraction = 0.0;
    }
    const double n = static_cast<double>(point_count);
    const double scaled = fraction * n;
    auto segment = static_cast<std::size_t>(scaled);
    if (segment >= point_count) {
        segment = point_count - 1;
    }
    double u = scaled - static_cast<double>(segment);
    if (u < 0.0) {
        u = 0.0;
    }
    auto uf = static_cast<float>(u);
    if (uf >= 1.0F) {
        uf = std::nextafter(1.0F, 0.0F);
    }
    return {segment, uf};
}

CurveSample catmull_rom_loop(std::span<const glm::vec3> points, double laps) {
    const std::size_t n = points.size();
    if (n < 4) {
        throw PreconditionError(
            fmt::format("scene::catmull_rom_loop(): expected at least 4 points, got {}", n));
    }
    const LoopLocation at = loop_location(n, laps);
    const std::size_t i = at.segment;
    // The neighbours wrap around; no `%` (an integer division each, and n >= 4).
    const glm::vec3& p0 = points[i == 0 ? n - 1 : i - 1];
    const glm::vec3& p1 = points[i];
    const glm::vec3& p2 = points[i + 1 < n ? i + 1 : i + 1 - n];
    const glm::vec3& p3 = points[i + 2 < n ? i + 2 : i + 2 - n];
    return {catmull_rom_point(p0, p1, p2, p3, at.u), catmull_rom_derivative(p0, p1, p2, p3, at.u)};
}

glm::mat3 align_basis(glm::vec3 tangent) noexcept {
    const float length = glm::length(tangent);
    if (!(length > 0.0F) || !std::isfinite(length)) {
        return glm::mat3(1.0F);
    }
    const glm::vec3 x = tangent / length;
    glm::vec3 z = glm::cross(x, align_reference_up);
    // |z| once for both the parallel test and the normalisation: the values of glm::length()
    // and glm::normalize() (v * (1 / sqrt(dot(v, v)))) with one square root fewer.
    float z_length = std::sqrt(glm::dot(z, z));
    if (z_length < align_parallel_tolerance) {
        z = glm::cross(x, align_fallback_up);
        z_length = std::sqrt(glm::dot(z, z));
    }
    z = z * (1.0F / z_length);
    const glm::vec3 y = glm::cross(z, x);
    return glm::mat3(x, y, z);
}

glm::mat3 align_basis_after(glm::vec3 tangent, glm::vec3 previous_y) noexcept {
    const float length = glm::length(tangent);
    if (!(length > 0.0F) || !std::isfinite(length)) {
        return align_basis(tangent);
    }
    const glm::vec3 x = tangent / length;
    glm::vec3 z = glm::cross(x, previous_y);
    const float z_length = glm::length(z);
    if (!(z_length >= align_parallel_tolerance)) { // also a non-finite previous_y
        return align_basis(tangent);
    }
    z = z / z_length;
    const glm::vec3 y = glm::normalize(glm::cross(z, x));
    return glm::mat3(x, y, z);
}

std::uint32_t carried_align_frames(double period_seconds, double frame_seconds) noexcept {
    const double frames = std::round(period_seconds / frame_seconds);
    if (!(frames >= 1.0)) { // also NaN
        return 1;
    }
    if (!(frames <= static_cast<double>(carried_align_max_frames))) {
        return carried_align_max_frames;
    }
    return static_cast<std::uint32_t>(frames);
}

glm::mat3 carried_align_basis(std::span<const glm::vec3> points, double laps,
                              std::uint32_t frames_per_lap) {
    if (points.size() < 4) {
        throw PreconditionError(fmt::format(
            "scene::carried_align_basis(): expected at least 4 points, got {}", points.size()));
    }
    if (frames_per_lap == 0) {
        throw PreconditionError(
            "scene::carried_align_basis(): expected frames_per_lap >= 1, got 0");
    }
    return detail::carried_align(
        [points](double at) { return catmull_rom_loop(points, at).derivative; }, laps,
        frames_per_lap);
}

} // namespace orrery::scene
