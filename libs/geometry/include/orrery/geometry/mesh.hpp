#pragma once
// The mesh value every generator returns and every consumer (model files, the renderer's upload)
// takes: an indexed triangle list with one normal and one texture coordinate per vertex.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <orrery/geometry/result.hpp>

namespace orrery::geometry {

/// An indexed triangle list. Triangles are counter-clockwise seen from the side the normals face.
/// Invariants (checked by validate()): positions, normals and uvs have the same size; tangents is
/// empty or has that size too; indices.size() is a multiple of 3 and every index < vertex_count().
struct MeshData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  ///< unit length
    std::vector<glm::vec2> uvs;      ///< texture coordinates, (0,0) = bottom-left of the image
    std::vector<glm::vec4> tangents; ///< optional: xyz unit tangent along +u, w = handedness (±1)
    std::vector<std::uint32_t> indices;

    [[nodiscard]] std::size_t vertex_count() const noexcept { return positions.size(); }
    [[nodiscard]] std::size_t triangle_count() const noexcept { return indices.size() / 3; }
    [[nodiscard]] bool has_tangents() const noexcept { return !tangents.empty(); }

    friend bool operator==(const MeshData&, const MeshData&) = default;
};

/// Checks the MeshData invariants; the error names the first one broken (no file, no line).
[[nodiscard]] Status validate(const MeshData& mesh);

} // namespace orrery::geometry
