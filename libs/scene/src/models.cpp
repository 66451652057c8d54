#include <orrery/scene/models.hpp>

#include <orrery/geometry/model_file.hpp>

#include "text.hpp"

namespace orrery::scene {

ModelLoad load_models(const Scene& scene) {
    ModelLoad out;
    out.meshes.resize(scene.models.size());
    for (std::size_t i = 0; i < scene.models.size(); ++i) {
        const FileEntry& entry = scene.models[i];
        Result<geometry::MeshData> mesh = geometry::read_model(entry.path);
        if (mesh) {
            out.meshes[i] = std::move(mesh).value();
        } else {
            out.errors.push_back(Error{scene.source.string(), entry.line,
                                       "cannot load model " + detail::quote_path(entry.file) +
                                           ": " + mesh.error().describe()});
        }
    }
    return out;
}

} // namespace orrery::scene
