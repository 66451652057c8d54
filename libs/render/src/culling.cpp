#include <orrery/render/culling.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace orrery::render {

BoundingSphere bounding_sphere(const geometry::MeshData& mesh) noexcept {
    if (mesh.positions.empty()) {
        return {};
    }
    glm::vec3 low = mesh.positions.front();
    glm::vec3 high = low;
    for (const glm::vec3& p : mesh.positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    const glm::vec3 center = 0.5f * (low + high);
    float radius2 = 0.0f;
    for (const glm::vec3& p : mesh.positions) {
        const glm::vec3 d = p - center;
        radius2 = std::max(radius2, glm::dot(d, d));
    }
    // A float ulp of headroom so a vertex exactly on the sphere is inside it after rounding.
    return {center, std::sqrt(radius2) * (1.0f + 1e-6f)};
}

float inner_radius(const geometry::MeshData& mesh, glm::vec3 center) noexcept {
    const std::size_t count = mesh.indices.size() / 3;
    if (count == 0) {
        return 0.0f;
    }
    float nearest = std::numeric_limits<float>::max();
    for (std::size_t t = 0; t < count; ++t) {
        const glm::vec3& a = mesh.positions[mesh.indices[3 * t]];
        const glm::vec3& b = mesh.positions[mesh.indices[3 * t + 1]];
        const glm::vec3& c = mesh.positions[mesh.indices[3 * t + 2]];
        const glm::vec3 normal = glm::cross(b - a, c - a);
        const float length = glm::length(normal);
        if (!(length > 0.0f)) {
            continue; // degenerate: no fragments
        }
        // Behind the plane: the front side's normal points from `center` towards the plane.
        const float distance = glm::dot(normal, a - center) / length;
        if (!(distance > 0.0f)) {
            return 0.0f;
        }
        nearest = std::min(nearest, distance);
    }
    return nearest == std::numeric_limits<float>::max() ? 0.0f : nearest;
}

BoundingSphere transform_sphere(const BoundingSphere& sphere, const glm::mat4& world) noexcept {
    const glm::vec3 center = glm::vec3(world * glm::vec4(sphere.center, 1.0f));
    const float scale = std::sqrt(std::max({glm::dot(glm::vec3(world[0]), glm::vec3(world[0])),
                                            glm::dot(glm::vec3(world[1]), glm::vec3(world[1])),
                                            glm::dot(glm::vec3(world[2]), glm::vec3(world[2]))}));
    return {center, sphere.radius * scale};
}

Frustum::Frustum(const glm::mat4& m) noexcept {
    // Rows of the matrix (glm is column-major: m[column][row]).
    const auto row = [&](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::vec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
    planes_ = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
    for (glm::vec4& p : planes_) {
        const float length = glm::length(glm::vec3(p));
        if (length > 0.0f) {
            p /= length;
        }
    }
}

void NdcRect::unite(const NdcRect& other) noexcept {
    if (other.empty()) {
        return;
    }
    if (empty()) {
        *this = other;
        return;
    }
    lo = glm::min(lo, other.lo);
    hi = glm::max(hi, other.hi);
}

NdcRect projected_rect(const BoundingSphere& sphere, const glm::mat4& clip_from_world) noexcept {
    // A corner centre + r (+-x +-y +-z) is, in clip space, the centre's image plus r times the
    // matrix's first three columns with those signs.
    const glm::vec4 center = clip_from_world * glm::vec4(sphere.center, 1.0f);
    const glm::vec4 ax = sphere.radius * clip_from_world[0];
    const glm::vec4 ay = sphere.radius * clip_from_world[1];
    const glm::vec4 az = sphere.radius * clip_from_world[2];
    NdcRect rect{glm::vec2(std::numeric_limits<float>::max()),
                 glm::vec2(std::numeric_limits<float>::lowest())};
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec4 q = center + ((corner & 1) != 0 ? ax : -ax) +
                            ((corner & 2) != 0 ? ay : -ay) + ((corner & 4) != 0 ? az : -az);
        if (!(q.w > 0.0f)) {
            return {glm::vec2(-1.0f), glm::vec2(1.0f)};
        }
        const glm::vec2 p = glm::vec2(q) / q.w;
        rect.lo = glm::min(rect.lo, p);
        rect.hi = glm::max(rect.hi, p);
    }
    rect.lo = glm::clamp(rect.lo, glm::vec2(-1.0f), glm::vec2(1.0f));
    rect.hi = glm::clamp(rect.hi, glm::vec2(-1.0f), glm::vec2(1.0f));
    return rect;
}

} // namespace orrery::render
