#pragma once
// A scene with everything it names read and decoded: the XML (libs/scene), every model's mesh and
// every texture's pixels. This is where files are read; the renderer only ever sees the decoded
// meshes and images. Loading checks everything the renderer would refuse later (its per-kind light
// limit, its texture limits), so a scene that loads is a scene that renders.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/model.hpp>
#include <orrery/geometry/result.hpp>
#include <orrery/render/image.hpp>
#include <orrery/scene/scene.hpp>

namespace orrery::stage {

/// One draw of a model: the triangles of one material (geometry::MeshPart) as a mesh of their own.
struct ModelPart {
    std::uint32_t mesh = 0;      ///< index into LoadedScene::meshes
    geometry::Material material; ///< the file's; `defined == false`: the <model>'s <color> is used
    /// The file's diffuse texture (MTL map_Kd, glTF baseColorTexture) as an index into
    /// Scene::textures; a <texture> on the <model> replaces it.
    std::optional<std::uint32_t> texture;
    /// The file's emissive texture (MTL map_Ke, glTF emissiveTexture) as an index into
    /// Scene::textures: it multiplies the material's emissive colour. Kept with a <texture> on
    /// the <model>, dropped with a <color> (which replaces the file's material).
    std::optional<std::uint32_t> emissive_texture;
};

/// How one Scene::models entry is drawn: one part per material, in the file's order.
struct LoadedModel {
    std::vector<ModelPart> parts;
};

struct LoadedScene {
    /// The scene as parsed, with the textures the model files name appended to Scene::textures
    /// (after the XML's own; a file both name is one entry). Such an entry's line is the line of
    /// the model's first use; an embedded glTF image has the model's path and `file` is its label.
    scene::Scene scene;
    std::vector<geometry::MeshData> meshes; ///< one per model part, model by model
    std::vector<LoadedModel> models;        ///< one per Scene::models entry, same order
    std::vector<render::Image> textures;    ///< one per Scene::textures entry, same order
    /// The <skybox> images decoded: none, one (equirectangular) or six (cube faces, all square
    /// and of one size), in Scene::skybox->images' order.
    std::vector<render::Image> sky;
};

/// Every problem a scene has, and the loaded scene when there is none.
struct LoadReport {
    std::optional<LoadedScene> scene; ///< set exactly when errors is empty
    /// Each names the scene file and the line of the element at fault (a model's or texture's
    /// own reader message follows), sorted by line.
    std::vector<Error> errors;
    /// What a model file carries that is not drawn (an undefined material, an unknown MTL
    /// statement, a glTF camera): each names the scene file and the model's line, then the
    /// reader's `file:line: message`. Never fatal.
    std::vector<Error> warnings;
    [[nodiscard]] bool ok() const noexcept { return errors.empty(); }
};

/// Reads the scene, its models and its textures (decoded on all cores) and checks the renderer's
/// limits; reports every problem found (what `engine --check` prints).
[[nodiscard]] LoadReport load_scene_report(const std::filesystem::path& xml);

/// As load_scene_report(), failing with the first problem (by line).
[[nodiscard]] Result<LoadedScene> load_scene(const std::filesystem::path& xml);
/// As load_scene(), and hands back the report's warnings (replacing `warnings`' contents), so a
/// program can show them at load (the engine prints them on stderr unless --quiet).
[[nodiscard]] Result<LoadedScene> load_scene_with_warnings(const std::filesystem::path& xml,
                                                           std::vector<Error>& warnings);

/// What the renderer would refuse in a scene whose files are read: more than
/// render::max_lights_per_kind lights of one kind (the error is at the first light over the
/// limit), more than render::max_texture_layers textures. Image sizes are checked when decoding.
[[nodiscard]] std::vector<Error> check_renderer_limits(const scene::Scene& scene);

} // namespace orrery::stage
