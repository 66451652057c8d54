#pragma once
// The interactive viewer: a scene in a GLFW window (OpenGL 4.5 core), drawn by stage::Stage, with
// the fly/orbit cameras, F5 reload and the Dear ImGui menu. docs/engine.md lists the keys and the
// menu. One Viewer at a time (GLFW and Dear ImGui keep global state).
//
//   auto viewer = viewer::Viewer::open("scene.xml", {}).value();
//   auto done = viewer.run();   // until Esc or the window is closed

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>

#include <orrery/geometry/result.hpp>
#include <orrery/postfx/settings.hpp>
#include <orrery/render/image.hpp>
#include <orrery/stage/camera.hpp>
#include <orrery/viewer/menu.hpp>
#include <orrery/viewer/window.hpp>

namespace orrery::viewer {

struct ViewerOptions {
    double start_time = 0.0; ///< scene time of the first frame, seconds
    bool paused = false;     ///< start with the time stopped (P toggles)
    bool vsync = true;       ///< wait for the display's refresh
    bool menu = true;        ///< start with the menu shown (F1 toggles)
    /// The post-processing the menu starts with; empty: the plain sRGB output.
    std::optional<postfx::Settings> post = postfx::Settings{};
    /// The look the menu starts with (render::Look::Course: the course's fixed-function lighting,
    /// no post-processing).
    render::Look look = render::Look::Modern;
    /// 0: run until closed. N > 0: stop after N frames, advancing the scene time by exactly
    /// 1/60 s a frame (unless paused), whatever the wall clock does: repeatable pictures.
    int frames = 0;
    /// With `frames`: write the last frame, menu included, to this PNG before stopping.
    std::filesystem::path screenshot;
    /// Called after each load of the scene (open() and every F5 reload, failed or not) with that
    /// load's warnings (stage::LoadReport::warnings), when there are any; empty: not called.
    std::function<void(std::span<const Error>)> on_warnings;
};

class Viewer {
public:
    /// Loads the scene (every problem named by file and line), opens a window the size of its
    /// <window> and uploads it. Fails with a one-line reason, pointing to --headless when there is
    /// no display.
    [[nodiscard]] static Result<Viewer> open(const std::filesystem::path& scene,
                                             const ViewerOptions& options);
    Viewer(Viewer&&) noexcept;
    Viewer& operator=(Viewer&&) noexcept;
    ~Viewer();

    /// One frame: events, camera input, drawing, the menu, the buffer swap. With `capture`, the
    /// frame as shown (menu included) is read back into it before the swap. Returns false once
    /// the viewer should stop (Esc, the window closed, `frames` reached); an Error when drawing
    /// fails or the final screenshot cannot be written.
    [[nodiscard]] Result<bool> step(render::Image* capture = nullptr);
    /// step() until it returns false; the first Error.
    [[nodiscard]] Status run();

    [[nodiscard]] GlWindow& window() noexcept;
    [[nodiscard]] MenuState& menu() noexcept;
    [[nodiscard]] stage::CameraRig& cameras() noexcept;

private:
    struct Impl;
    explicit Viewer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace orrery::viewer
