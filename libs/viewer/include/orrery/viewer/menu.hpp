#pragma once
// The viewer's Dear ImGui menu (F1 shows and hides it): statistics, time, camera, debug views,
// post-processing and the scene tree. It edits a MenuState the viewer's loop owns; it never
// touches GL or the scene itself, so it can be drawn into any ImGui frame (the tests draw it
// without a window).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <orrery/geometry/result.hpp>
#include <orrery/postfx/settings.hpp>
#include <orrery/render/pass_timer.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/stage/camera.hpp>
#include <orrery/stage/frame_builder.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/picking.hpp>

namespace orrery::viewer {

/// Post-processing as the menu edits it.
struct MenuPost {
    /// Through the postfx pipeline; false: the plain sRGB resolve.
    bool enabled = true;
    postfx::Settings settings;
    /// What FrameRequest::post takes: empty for the plain resolve.
    [[nodiscard]] std::optional<postfx::Settings> active() const {
        return enabled ? std::optional(settings) : std::nullopt;
    }
};

struct MenuState {
    bool visible = true;
    /// Open every section and the first levels of the scene tree once (tests, screenshots).
    bool expand_all = false;
    // Time.
    bool paused = false;
    float speed = 1.0f;
    double time = 0.0;
    float scrub_range = 120.0f; ///< seconds the time slider spans
    // Views.
    render::ViewOptions view;
    stage::FrameSwitches switches;
    MenuPost post;
    // Requests the main loop carries out after the frame.
    bool reload_requested = false;
    bool screenshot_requested = false;
    bool reset_camera_requested = false;
    /// The latest message for the user (a screenshot's path, a reload's outcome).
    std::string message;
    /// Children of each scene node (rebuilt when the scene changes).
    std::vector<std::vector<std::uint32_t>> children;
    /// The selected object (a click on it in the picture); empty: nothing selected.
    std::optional<stage::PickHit> selection;
    /// Open the scene tree down to the selection and scroll it into view at the next menu draw.
    bool reveal_selection = false;
    /// Set by the menu's "clear selection" button.
    bool clear_selection_requested = false;
};

/// What the menu shows but does not change.
struct MenuContext {
    const stage::LoadedScene& scene;
    const scene::Frame& frame;
    const render::RenderStats& stats;
    /// GPU time per pass of a recent frame (the stage's timer lags a few frames).
    const render::PassTimes& passes;
    int passes_every = 1;  ///< the stage times one frame in this many
    float frame_ms = 0.0f; ///< smoothed CPU time between frames
    float fps = 0.0f;
    const std::optional<Error>& reload_error;
    const std::string& gl_info;
};

/// The children lists of `scene`'s nodes, for the tree view.
[[nodiscard]] std::vector<std::vector<std::uint32_t>> node_children(const scene::Scene& scene);

/// Draws the menu window for this frame (between ImGui::NewFrame() and ImGui::Render()).
void draw_menu(MenuState& state, stage::CameraRig& rig, const MenuContext& context);

} // namespace orrery::viewer
