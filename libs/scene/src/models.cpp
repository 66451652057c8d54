#include <orrery/scene/models.hpp>

#include "text.hpp"

namespace orrery::scene {

ModelLoad load_models(const Scene& scene) {
    ModelLoad out;
    out.models.resize(scene.models.size());
    for (std::size_t i = 0; i < scene.models.size(); ++i) {
        const FileEntry& entry = scene.models[i];
        Result<geometry::ModelData> model = geometry::read_model_data(entry.path);
        if (model) {
            out.models[i] = std::move(model).value();
        } else {
            out.errors.push_back(Error{scene.source.string(), entry.line,
                                       "cannot load model " + detail::quote_path(entry.file) +
                                           ": " + model.error().describe()});
        }
    }
    return out;
}

} // namespace orrery::scene
