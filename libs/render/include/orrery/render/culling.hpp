#pragma once
// View-frustum culling: a bounding sphere per mesh, moved and scaled by each draw's world
// matrix, tested against the six planes of the camera's clip volume. Conservative: a sphere that
// touches the frustum is kept, so culling never changes the picture.

#include <array>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <orrery/geometry/mesh.hpp>

namespace orrery::render {

/// A sphere in some space (model or world units).
struct BoundingSphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f; ///< >= 0
};

/// A sphere around every position of `mesh`: centred on the box of the positions, the radius
/// the largest distance from that centre. An empty mesh gives radius 0 at the origin.
[[nodiscard]] BoundingSphere bounding_sphere(const geometry::MeshData& mesh) noexcept;

/// The radius of the largest ball around `center` (model space) from whose every point each
/// triangle of `mesh` is seen from behind (its counter-clockwise side facing away): the
/// distance from `center` to the nearest triangle's plane when `center` is behind every one,
/// else 0 (also for a mesh without triangles). Degenerate triangles, which draw nothing, are
/// skipped. A light inside that ball lights none of the mesh's front faces: a closed convex mesh
/// around its light, such as a sun, casts no shadow into that light's maps.
[[nodiscard]] float inner_radius(const geometry::MeshData& mesh, glm::vec3 center) noexcept;

/// `sphere` through `world`: the centre transformed, the radius scaled by the longest of the
/// matrix's three axis columns (so it holds for any scale and shear of an affine matrix).
[[nodiscard]] BoundingSphere transform_sphere(const BoundingSphere& sphere,
                                              const glm::mat4& world) noexcept;

/// The six planes of a clip volume (-w <= x, y, z <= w), world space when made from
/// projection * view.
class Frustum {
public:
    /// Gribb and Hartmann's planes of `clip_from_world` (projection * view), normalised.
    explicit Frustum(const glm::mat4& clip_from_world) noexcept;
    /// True when the sphere is wholly outside one of the planes (it cannot be seen). Inline: the
    /// renderer tests every draw against every map's frustum each frame.
    [[nodiscard]] bool outside(const BoundingSphere& sphere) const noexcept {
        for (const glm::vec4& p : planes_) {
            if (glm::dot(glm::vec3(p), sphere.center) + p.w < -sphere.radius) {
                return true;
            }
        }
        return false;
    }

private:
    std::array<glm::vec4, 6> planes_{}; // xyz: inward unit normal, w: offset
};

/// An axis-aligned rectangle of a clip volume's x-y extent in normalised device coordinates
/// ([-1, 1] on both axes). Empty unless lo is below hi on both axes.
struct NdcRect {
    glm::vec2 lo{1.0f};
    glm::vec2 hi{-1.0f};
    [[nodiscard]] bool empty() const noexcept { return !(lo.x < hi.x && lo.y < hi.y); }
    /// Grows to cover `other` too (an empty one adds nothing).
    void unite(const NdcRect& other) noexcept;
};

/// Where `sphere` can land when projected by `clip_from_world` (projection * view): the box
/// around the projections of the eight corners of the cube around it, clamped to [-1, 1]; the
/// whole extent when a corner lies on or behind the eye plane (clip w <= 0), where a
/// perspective projection has no bound. Conservative: every point of the sphere projects inside
/// it (the cube is the hull of its corners, and w > 0 on all of it).
[[nodiscard]] NdcRect projected_rect(const BoundingSphere& sphere,
                                     const glm::mat4& clip_from_world) noexcept;

} // namespace orrery::render
