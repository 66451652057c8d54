#pragma once
// `engine SCENE.xml`: the interactive window (GLFW, OpenGL 4.5 core, Dear ImGui menu). See
// docs/engine.md for the keys and the menu.

#include <filesystem>
#include <optional>

#include "scene_bridge.hpp"

namespace CLI {
class App;
}

namespace orrery::engine {

struct WindowOptions {
    bool pause = false;         ///< --pause: start with time stopped
    bool no_vsync = false;      ///< --no-vsync
    bool no_menu = false;       ///< --no-menu: start with the menu hidden (F1 shows it)
    bool no_postfx = false;     ///< --no-postfx: start with the plain sRGB output
    bool menu_expanded = false; ///< --menu-expanded (for tests): every menu section open
    /// --resize WxH (for tests): resize the window to W x H after the first frame, as a user
    /// dragging its border would. 0 x 0: no resize.
    int resize_width = 0;
    int resize_height = 0;
    /// --frames N (for tests): render exactly N frames, advancing time by 1/60 s each (unless
    /// paused), then exit 0.
    int frames = 0;
    /// --screenshot PATH (for tests): write the last frame (with the menu) to PATH.
    std::filesystem::path screenshot;
};

/// Declares the window mode's flags on `app`.
void add_window_options(CLI::App& app, WindowOptions& options);

/// Opens the window on `scene` at time `time` (default 0) and runs until Esc or the window is
/// closed; the post-processing starts as `post` (the command line's --bloom, --exposure, ...;
/// null: postfx's defaults). Returns 0, or 2 with a one-line message when the scene is bad or no
/// window can be opened (no display: the message points to --headless).
int run_window(const std::filesystem::path& scene, std::optional<double> time,
               const WindowOptions& options, const PostProcessing* post = nullptr);

} // namespace orrery::engine
