#include <orrery/render/culling.hpp>

#include <algorithm>
#include <cmath>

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

bool Frustum::outside(const BoundingSphere& sphere) const noexcept {
    for (const glm::vec4& p : planes_) {
        if (glm::dot(glm::vec3(p), sphere.center) + p.w < -sphere.radius) {
            return true;
        }
    }
    return false;
}

} // namespace orrery::render
