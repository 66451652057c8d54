#pragma once
// The one step of scene loading that reads model contents: every distinct model file once, with
// geometry's model readers (with their materials: OBJ/MTL, glTF). Separate from load_scene() so
// tools that only need the scene graph (engine --inspect) never read meshes.

#include <vector>

#include <orrery/geometry/model.hpp>
#include <orrery/geometry/result.hpp>
#include <orrery/scene/scene.hpp>

namespace orrery::scene {

struct ModelLoad {
    /// One model per Scene::models entry, same order (index = Draw::model): its mesh, materials
    /// and parts (geometry::read_model_data); an empty ModelData where that file failed to load.
    std::vector<geometry::ModelData> models;
    /// One per model that failed: the scene file, the line of the model's first use, and the
    /// model reader's own `file:line: message`.
    std::vector<Error> errors;
    [[nodiscard]] bool ok() const noexcept { return errors.empty(); }
};

/// Reads every model of `scene.models` once, in table order, and reports every failure.
[[nodiscard]] ModelLoad load_models(const Scene& scene);

} // namespace orrery::scene
