#include <orrery/geometry/course_uv.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <orrery/geometry/result.hpp>

namespace orrery::geometry {

MeshData course_plane_uvs(const MeshData& plane, std::uint32_t divisions, CourseUv mapping) {
    const std::size_t d = divisions;
    if (d == 0 || plane.vertex_count() != (d + 1) * (d + 1) || plane.indices.size() != 6 * d * d ||
        plane.uvs.size() != plane.vertex_count() || plane.normals.size() != plane.vertex_count() ||
        plane.has_tangents()) {
        throw PreconditionError("geometry::course_plane_uvs(): expected plane(length, " +
                                std::to_string(divisions) + ") without tangents, got " +
                                std::to_string(plane.vertex_count()) + " vertices, " +
                                std::to_string(plane.indices.size()) + " indices" +
                                (plane.has_tangents() ? " and tangents" : ""));
    }
    MeshData out;
    out.positions.reserve(4 * d * d);
    out.normals.reserve(4 * d * d);
    out.uvs.reserve(4 * d * d);
    out.indices.reserve(plane.indices.size());
    // New vertex of (cell, old vertex): each cell's four corners once.
    std::vector<std::uint32_t> corner(plane.vertex_count(), 0);
    std::vector<std::size_t> corner_cell(plane.vertex_count(), d * d); // none yet
    const auto dd = static_cast<float>(d);
    for (std::size_t t = 0; t < plane.indices.size(); t += 3) {
        const std::uint32_t* tri = plane.indices.data() + t;
        // The triangle's cell, from the centre of its plane() coordinates.
        const glm::vec2 centre = (plane.uvs[tri[0]] + plane.uvs[tri[1]] + plane.uvs[tri[2]]) / 3.0F;
        const auto column = std::min(d - 1, static_cast<std::size_t>(centre.x * dd));
        const auto row = std::min(d - 1, static_cast<std::size_t>(centre.y * dd));
        const std::size_t cell = row * d + column;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = tri[k];
            if (corner_cell[v] != cell) {
                corner_cell[v] = cell;
                corner[v] = static_cast<std::uint32_t>(out.positions.size());
                const glm::vec2 uv = plane.uvs[v];
                glm::vec2 course = uv;
                if (mapping == CourseUv::Course2021) {
                    course =
                        uv * dd - glm::vec2(static_cast<float>(column), static_cast<float>(row));
                } else {
                    // Row k shows band d-1-k: v + (d-1-2k) / d.
                    const double shift =
                        (static_cast<double>(d) - 1.0 - 2.0 * static_cast<double>(row)) /
                        static_cast<double>(d);
                    course.y = static_cast<float>(static_cast<double>(uv.y) + shift);
                }
                out.positions.push_back(plane.positions[v]);
                out.normals.push_back(plane.normals[v]);
                out.uvs.push_back(course);
            }
            out.indices.push_back(corner[v]);
        }
    }
    return out;
}

MeshData course_patch_uvs(MeshData patches, CourseUv /*mapping: the same for both*/) {
    if (patches.has_tangents()) {
        throw PreconditionError(
            "geometry::course_patch_uvs(): expected a mesh without tangents, got tangents");
    }
    for (glm::vec2& uv : patches.uvs) {
        uv = glm::vec2(1.0F) - uv;
    }
    return patches;
}

} // namespace orrery::geometry
