#pragma once
// The one frame loop: a loaded scene on the GPU, drawn at an instant from its own camera or an
// interactive one, through the presenter into any framebuffer. The window, `engine --headless`,
// the tests and the benchmarks all draw with Stage::draw(), so they show the same picture of the
// same instant.
//
//   auto loaded = stage::load_scene("scene.xml").value();
//   auto stage = stage::Stage::create(loaded, 800, 600).value();   // needs a current GL context
//   stage.draw({.time = 2.5}, 0);                                   // into the default framebuffer

#include <memory>
#include <optional>
#include <vector>

#include <orrery/geometry/result.hpp>
#include <orrery/postfx/settings.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/pass_timer.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>
#include <orrery/stage/frame_builder.hpp>
#include <orrery/stage/loaded_scene.hpp>
#include <orrery/stage/picking.hpp>

namespace orrery::stage {

/// One frame to draw.
struct FrameRequest {
    double time = 0.0; ///< scene time, seconds
    /// The camera pose to draw from (an interactive camera's); empty: the scene's <camera>.
    std::optional<scene::Camera> camera;
    /// Debug views; empty: default_view(scene) (wireframe for an unlit scene).
    std::optional<render::ViewOptions> view;
    FrameSwitches switches;
    /// Post-processing (bloom, tone curve, gamma); empty: the plain sRGB resolve. The course look
    /// (view->look == render::Look::Course) has none: its colour is written as lit and clamped.
    std::optional<postfx::Settings> post = postfx::Settings{};
};

struct StageOptions {
    render::RendererOptions renderer;
    /// Time each pass of every draw() (pass_timer()): for the window's menu and `engine
    /// --headless --stats`.
    bool pass_timing = false;
    /// How: GL timer queries, or the wall clock around glFinish() (render::PassClock).
    render::PassClock pass_clock = render::PassClock::Gpu;
    /// Time one draw() in this many (>= 1; render::PassTimer::create()'s `every`): the window's
    /// menu shows times refreshed a few times a second without paying for queries every frame.
    int pass_timing_every = 1;
};

class Stage {
public:
    /// Compiles the shaders, uploads every mesh and texture of `scene` and creates width x height
    /// targets. Keeps `scene` by reference: it must outlive the Stage. Needs a current GL 4.5
    /// context. Precondition: width, height >= 1.
    [[nodiscard]] static Result<Stage> create(const LoadedScene& scene, int width, int height,
                                              const StageOptions& options = {});
    Stage(Stage&&) noexcept;
    Stage& operator=(Stage&&) noexcept;
    ~Stage();

    /// New targets for a new size (no-op when unchanged). Precondition: width, height >= 1.
    [[nodiscard]] Status resize(int width, int height);
    [[nodiscard]] int width() const noexcept;
    [[nodiscard]] int height() const noexcept;

    /// Evaluates the scene at request.time, builds the renderer's input, draws it into the HDR
    /// target and presents it into framebuffer `destination` (0 = the default framebuffer, which
    /// must be width() x height()). No readback: the GL work may still be queued.
    /// Precondition: request.post, when set, passes postfx::validate().
    [[nodiscard]] Status draw(const FrameRequest& request, unsigned destination);

    /// What the last draw() shows at pixel (x, y) (from the left, from the top): waits for the GL.
    /// Empty for the background. Precondition: a draw() happened, (x, y) inside width x height.
    [[nodiscard]] std::optional<PickHit> pick(int x, int y) const;
    /// The same without waiting: queues the read of (x, y) of the last draw() (replacing a pick
    /// still pending) and returns at once; poll_pick() hands the answer over a frame or so later.
    void request_pick(int x, int y);
    /// The answer to the last request_pick() once the GL has it (returned once): `hit` empty for
    /// the background. Empty while it is pending or when none is.
    struct PickAnswer {
        int x = 0, y = 0;
        std::optional<PickHit> hit;
    };
    [[nodiscard]] std::optional<PickAnswer> poll_pick();

    /// The HDR target draw() renders into before presenting (linear colour, RGBA16F).
    [[nodiscard]] const render::RenderTarget& hdr_target() const noexcept;
    /// The frame the last draw() evaluated (its camera is the one drawn from).
    [[nodiscard]] const scene::Frame& frame() const noexcept;
    /// What the last draw() drew.
    [[nodiscard]] const render::RenderStats& stats() const noexcept;
    /// The pass timer (disabled unless StageOptions::pass_timing): draw() begins a frame and
    /// times Pass::Scene and the presenter's passes; a caller drawing more into the same frame
    /// (the window's menu) times it with begin(Pass::Menu) / end(Pass::Menu).
    [[nodiscard]] render::PassTimer& pass_timer() noexcept;
    [[nodiscard]] const LoadedScene& scene() const noexcept;
    /// The renderer layer of each Scene::textures entry.
    [[nodiscard]] const std::vector<int>& texture_layers() const noexcept;

private:
    struct Impl;
    explicit Stage(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace orrery::stage
