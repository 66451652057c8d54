#include <orrery/geometry/mesh.hpp>

#include <string>

namespace orrery::geometry {

Status validate(const MeshData& mesh) {
    const std::size_t n = mesh.positions.size();
    if (mesh.normals.size() != n || mesh.uvs.size() != n) {
        return Error{"", 0,
                     "mesh has " + std::to_string(n) + " positions but " +
                         std::to_string(mesh.normals.size()) + " normals and " +
                         std::to_string(mesh.uvs.size()) + " texture coordinates"};
    }
    if (!mesh.tangents.empty() && mesh.tangents.size() != n) {
        return Error{"", 0,
                     "mesh has " + std::to_string(n) + " positions but " +
                         std::to_string(mesh.tangents.size()) + " tangents"};
    }
    if (mesh.indices.size() % 3 != 0) {
        return Error{"", 0,
                     "index count " + std::to_string(mesh.indices.size()) +
                         " is not a multiple of 3"};
    }
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        if (mesh.indices[i] >= n) {
            return Error{"", 0,
                         "index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
                             " but the mesh has only " + std::to_string(n) + " vertices"};
        }
    }
    return Ok{};
}

} // namespace orrery::geometry
