#include <orrery/scene/models.hpp>

#include <new>
#include <vector>

#include "text.hpp"

namespace orrery::scene {

ModelLoad load_models(const Scene& scene) {
    ModelLoad out;
    out.models.resize(scene.models.size());
    for (std::size_t i = 0; i < scene.models.size(); ++i) {
        const FileEntry& entry = scene.models[i];
        // Out of memory while one model is read (the file is bounded, its mesh is not) is that
        // model's error, naming it, and the models read so far are dropped with it.
        Result<geometry::ModelData> model = Error{entry.path.string(), 0, ""};
        try {
            model = geometry::read_model_data(entry.path);
        } catch (const std::bad_alloc&) {
            out.models = std::vector<geometry::ModelData>(scene.models.size());
            model =
                Error{entry.path.string(), 0, "out of memory reading the model (see ulimit -v)"};
        }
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
