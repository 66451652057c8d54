#pragma once
// The bridge between the scene library (a Scene evaluated into a Frame) and the renderer (plain
// FrameInput structs): loading a scene with its meshes, uploading it, and turning each evaluated
// frame into what Renderer::render() draws. The window mode uses it; the headless mode can too, so
// both draw the same picture of the same instant.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/result.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>

namespace orrery::engine {

/// A scene and the meshes of its models (one per Scene::models entry, same order).
struct LoadedScene {
    scene::Scene scene;
    std::vector<geometry::MeshData> meshes;
};

/// load_scene() then load_models(): the first problem as an Error naming the file and line.
[[nodiscard]] Result<LoadedScene> load_scene_and_models(const std::filesystem::path& xml);

/// A scene's GPU side: the renderer holding its meshes (MeshId = model index) and textures.
struct GpuScene {
    render::Renderer renderer;
    std::vector<int> texture_layers; ///< per Scene::textures entry: its layer in the array
};

/// Creates a renderer and uploads every mesh and texture of `loaded`. Needs a current GL 4.5
/// context. Fails when a shader does not compile or a texture does not decode.
[[nodiscard]] Result<GpuScene> upload_scene(const LoadedScene& loaded,
                                            const render::RendererOptions& options = {});

/// What the user switched off.
struct FrameSwitches {
    bool textures = true;             ///< false: every draw untextured
    std::vector<bool> lights_enabled; ///< per Scene::lights entry; missing entries count as on
};

/// Fills `out` (reusing its vectors) with `frame` as seen by `camera`: the scene's lights (minus
/// those switched off), one DrawItem per Frame::draws entry with its material converted from the
/// scene's display colours to linear, the curves as closed paths. An unlit scene (no <lights>)
/// gets no light and a global ambient of zero, so it shows only emissive colour; the caller
/// draws such scenes as wireframes, as the course's reference pictures do.
void build_frame_input(const scene::Frame& frame, const GpuScene& gpu, const render::Camera& camera,
                       const FrameSwitches& switches, render::FrameInput& out);

/// The scene's own camera for a width x height picture, as the renderer wants it.
[[nodiscard]] render::Camera scene_camera(const scene::Scene& scene, int width, int height);

/// The views a scene starts with: wireframe for an unlit scene (the course's phase 1-3 pictures
/// are white wireframes), filled otherwise.
[[nodiscard]] render::ViewOptions default_view(const scene::Scene& scene);

/// The whole frame at time t from the scene's camera, width x height, as the window shows it
/// with the menu hidden: render into an HDR target, then SrgbResolve into an 8-bit one, read
/// back. Needs a current GL 4.5 context (e.g. a render::HeadlessContext).
[[nodiscard]] Result<render::Image> render_offscreen(const LoadedScene& loaded, double t, int width,
                                                     int height);

} // namespace orrery::engine
