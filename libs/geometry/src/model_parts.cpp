#include <orrery/geometry/model.hpp>

#include <limits>

#include <orrery/geometry/model_file.hpp>

namespace orrery::geometry {

MeshData part_mesh(const ModelData& model, const MeshPart& part) {
    const MeshData& from = model.mesh;
    MeshData out;
    out.indices.reserve(part.index_count);
    // Old index -> new index; a part of a large model uses a fraction of its vertices, so a map
    // the size of the model is still cheaper than hashing every corner.
    constexpr std::uint32_t unseen = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> renumber(from.vertex_count(), unseen);
    const bool tangents = from.has_tangents();
    for (std::uint32_t k = part.first_index; k < part.first_index + part.index_count; ++k) {
        const std::uint32_t old = from.indices[k];
        if (renumber[old] == unseen) {
            renumber[old] = static_cast<std::uint32_t>(out.positions.size());
            out.positions.push_back(from.positions[old]);
            out.normals.push_back(from.normals[old]);
            out.uvs.push_back(from.uvs[old]);
            if (tangents) {
                out.tangents.push_back(from.tangents[old]);
            }
        }
        out.indices.push_back(renumber[old]);
    }
    return out;
}

Result<ModelData> read_model_data(const std::filesystem::path& path) {
    switch (model_format(path)) {
    case ModelFormat::Obj:
        return read_obj(path);
    case ModelFormat::Gltf:
    case ModelFormat::Glb:
        return read_gltf(path);
    case ModelFormat::Orrery3d:
        break;
    }
    Result<MeshData> mesh = read_model(path);
    if (!mesh) {
        return mesh.error();
    }
    ModelData model;
    model.mesh = std::move(mesh).value();
    if (!model.mesh.indices.empty()) {
        model.materials.emplace_back();
        model.parts.push_back({0, static_cast<std::uint32_t>(model.mesh.indices.size()), 0});
    }
    return model;
}

} // namespace orrery::geometry
