#pragma once
// The bridge between the scene library (a Scene evaluated into a Frame) and the renderer (plain
// FrameInput structs): loading a scene with its meshes, uploading it, and turning each evaluated
// frame into what Renderer::render() draws. The window mode uses it; the headless mode can too, so
// both draw the same picture of the same instant.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/result.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>
#if ORRERY_ENGINE_POSTFX
#include <orrery/postfx/pipeline.hpp>
#include <orrery/postfx/settings.hpp>
#endif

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

/// The post-processing to apply to a frame: the postfx library's settings when the engine is
/// built with it (ORRERY_ENGINE_POSTFX), else nothing.
#if ORRERY_ENGINE_POSTFX
using PostProcessing = postfx::Settings;
#else
struct PostProcessing {};
#endif

/// The HDR target the renderer draws into and the step that turns it into display pixels: the
/// postfx pipeline (bloom, tone curve, gamma) or the renderer's plain sRGB resolve.
class Presenter {
public:
    /// Needs a current GL 4.5 context. Precondition: width, height >= 1.
    [[nodiscard]] static Result<Presenter> create(int width, int height);
    /// New targets for a new size (no-op when unchanged).
    [[nodiscard]] Status resize(int width, int height);
    [[nodiscard]] const render::RenderTarget& hdr_target() const noexcept { return hdr_; }
    [[nodiscard]] int width() const noexcept { return hdr_.width(); }
    [[nodiscard]] int height() const noexcept { return hdr_.height(); }
    /// Writes hdr_target() as display colour into framebuffer `destination` (0 = default):
    /// through postfx with `post`, or with the plain sRGB resolve when `post` is null.
    [[nodiscard]] Status present(const PostProcessing* post, unsigned destination);

private:
    Presenter() = default;
    render::RenderTarget hdr_;
    std::optional<render::SrgbResolve> srgb_;
#if ORRERY_ENGINE_POSTFX
    std::optional<postfx::Pipeline> pipeline_;
#endif
};

/// A loaded scene drawn from its own camera into an 8-bit offscreen target: what the window
/// shows with the menu hidden, for tests, benchmarks and pictures. Keeps `loaded` by reference.
class OffscreenRenderer {
public:
    /// Uploads the scene and creates width x height targets. Needs a current GL 4.5 context.
    [[nodiscard]] static Result<OffscreenRenderer> create(const LoadedScene& loaded, int width,
                                                          int height);
    /// Draws the frame at time t (no readback; the GL work may still be queued).
    [[nodiscard]] Status draw(double t, const PostProcessing* post = nullptr);
    /// Reads the last drawn frame back (waits for the GL).
    [[nodiscard]] render::Image read() const;
    [[nodiscard]] const render::RenderStats& stats() const noexcept {
        return gpu_.renderer.stats();
    }

private:
    OffscreenRenderer(const LoadedScene& loaded, GpuScene gpu, Presenter presenter,
                      render::RenderTarget display);
    const LoadedScene* loaded_;
    GpuScene gpu_;
    Presenter presenter_;
    render::RenderTarget display_;
    scene::Frame frame_;
    render::FrameInput input_;
};

/// OffscreenRenderer::create(), draw(t, post), read() in one call.
[[nodiscard]] Result<render::Image> render_offscreen(const LoadedScene& loaded, double t, int width,
                                                     int height,
                                                     const PostProcessing* post = nullptr);

} // namespace orrery::engine
