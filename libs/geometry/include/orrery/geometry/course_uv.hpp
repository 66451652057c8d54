#pragma once
// Texture coordinates as the course's own generators wrote them, where they differ from Orrery's
// (read off the course's screenshots 4_6.png and 4_7.png: docs/CONFORMANCE.md, note (e)). The
// box, sphere and cone map as Orrery's do; the plane and the Bezier patches do not. For the
// course look's conformance (`generator ... --uv course`); Orrery's own mapping stays the default.

#include <cstdint>

#include <orrery/geometry/mesh.hpp>

namespace orrery::geometry {

/// Which course generator's texture coordinates.
enum class CourseUv : std::uint8_t {
    /// The 2022/23–2024/25 set (4_6.png): on the plane the rows of cells show the texture's
    /// bands in reverse order (row k from the +Z edge shows band d-1-k of plane()'s v, each the
    /// right way up), u as plane()'s; on the patches u and v run backwards: (1 - u, 1 - v).
    Course2023,
    /// The 2021/22 set (4_7.png): every cell of the plane shows the whole texture, upright as
    /// plane()'s; the patches as Course2023.
    Course2021,
};

/// `plane` (a mesh made by plane(length, d) without tangents) with the course's texture
/// coordinates. The cells no longer share vertices along the rows' edges (their texture
/// coordinates differ there): vertices 4 d^2, indices 6 d^2, the triangles, positions and
/// normals as plane()'s. Precondition: `plane` is plane(length, d)'s shape: (d+1)^2 vertices,
/// 6 d^2 indices, d >= 1 (throws orrery::PreconditionError otherwise).
[[nodiscard]] MeshData course_plane_uvs(const MeshData& plane, std::uint32_t divisions,
                                        CourseUv mapping);

/// `patches` (a mesh made by tessellate(), without tangents) with the course's texture
/// coordinates: uv -> (1 - u, 1 - v) for both mappings. Precondition: no tangents (throws
/// orrery::PreconditionError otherwise: flipped coordinates would need them rebuilt).
[[nodiscard]] MeshData course_patch_uvs(MeshData patches, CourseUv mapping);

} // namespace orrery::geometry
