#include <orrery/stage/stage.hpp>

#include <orrery/scene/plan.hpp>
#include <orrery/stage/presenter.hpp>

namespace orrery::stage {

struct Stage::Impl {
    const LoadedScene* scene = nullptr;
    render::Renderer renderer;
    std::vector<int> texture_layers;
    Presenter presenter;
    // The time-independent part of evaluation, made once: without paths (most frames draw none;
    // a frame that shows them samples them itself).
    scene::EvaluationPlan plan;
    // Reused every frame.
    scene::Frame frame;
    render::FrameInput input;
    render::PassTimer timer;
    // Picking without a stall: the pixel goes through a pixel-buffer object; the camera it was
    // drawn with is kept to place the hit in the world.
    render::PixelProbe probe;
    scene::CameraFrame probe_camera;
    int probe_x = 0, probe_y = 0, probe_width = 1, probe_height = 1;
};

Stage::Stage(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Stage::Stage(Stage&&) noexcept = default;
Stage& Stage::operator=(Stage&&) noexcept = default;
Stage::~Stage() = default;

Result<Stage> Stage::create(const LoadedScene& scene, int width, int height,
                            const StageOptions& options) {
    auto renderer = render::Renderer::create(options.renderer);
    if (!renderer) {
        return renderer.error();
    }
    for (std::size_t m = 0; m < scene.models.size(); ++m) {
        for (const ModelPart& part : scene.models[m].parts) {
            (void)renderer->add_mesh(scene.meshes[part.mesh], scene.scene.models[m].file);
        }
    }
    std::vector<int> layers;
    layers.reserve(scene.textures.size());
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        layers.push_back(renderer->add_texture(scene.textures[i], scene.scene.textures[i].file));
    }
    if (!scene.sky.empty()) {
        renderer->set_sky(scene.sky);
    }
    auto presenter = Presenter::create(width, height);
    if (!presenter) {
        return presenter.error();
    }
    auto impl =
        std::unique_ptr<Impl>(new Impl{&scene,
                                       std::move(*renderer),
                                       std::move(layers),
                                       std::move(*presenter),
                                       scene::EvaluationPlan(scene.scene, {.curves = false}),
                                       {},
                                       {},
                                       {},
                                       render::PixelProbe::create("pick probe"),
                                       {}});
    if (options.pass_timing) {
        impl->timer = render::PassTimer::create(3, options.pass_clock, options.pass_timing_every);
        impl->presenter.set_pass_timer(&impl->timer); // the Impl stays where it is
        impl->renderer.set_pass_timer(&impl->timer);
    }
    return Stage(std::move(impl));
}

Status Stage::resize(int width, int height) {
    return impl_->presenter.resize(width, height);
}

int Stage::width() const noexcept {
    return impl_->presenter.width();
}

int Stage::height() const noexcept {
    return impl_->presenter.height();
}

Status Stage::draw(const FrameRequest& request, unsigned destination) {
    Impl& s = *impl_;
    const scene::Scene& scene = s.scene->scene;
    const render::ViewOptions view = request.view.value_or(default_view(scene));
    const float aspect = static_cast<float>(width()) / static_cast<float>(height());
    // The course look animates `align` as the course's engine did (curve.hpp, AlignRule).
    const scene::AlignOptions align{.rule = view.look == render::Look::Course
                                                ? scene::AlignRule::CarriedUp
                                                : scene::AlignRule::FixedUp};
    scene::evaluate_into(scene, s.plan, request.time, s.frame,
                         {.curves = view.paths, .aspect = aspect, .align = align});
    if (request.camera) {
        s.frame.camera = scene::camera_frame(*request.camera, aspect);
    }
    build_frame_input(s.frame, s.scene->models, s.texture_layers, request.switches, s.input,
                      view.look);
    s.timer.begin_frame(); // the renderer times Pass::Scene, the presenter the rest
    if (Status drawn = s.renderer.render(s.input, view, s.presenter.hdr_target()); !drawn) {
        // Loading checked the renderer's limits, so this is rare; name the scene at least.
        return Error{scene.source.string(), 0, drawn.error().describe()};
    }
    if (view.look == render::Look::Course) {
        return s.presenter.present_display(destination);
    }
    return s.presenter.present(request.post, destination);
}

std::optional<PickHit> Stage::pick(int x, int y) const {
    const Impl& s = *impl_;
    const render::PixelSample sample =
        render::read_pixel_sample(s.presenter.hdr_target(), Presenter::id_attachment, x, y);
    return resolve_pick(s.scene->scene, s.frame.draws, s.frame.camera, sample, x, y, width(),
                        height());
}

void Stage::request_pick(int x, int y) {
    Impl& s = *impl_;
    s.probe.request(s.presenter.hdr_target(), Presenter::id_attachment, x, y);
    s.probe_camera = s.frame.camera;
    s.probe_x = x;
    s.probe_y = y;
    s.probe_width = width();
    s.probe_height = height();
}

std::optional<Stage::PickAnswer> Stage::poll_pick() {
    Impl& s = *impl_;
    const std::optional<render::PixelSample> sample = s.probe.poll();
    if (!sample) {
        return std::nullopt;
    }
    // The draws keep their order from frame to frame (the scene is the same): the id of the
    // earlier frame names the same draw now.
    return PickAnswer{s.probe_x, s.probe_y,
                      resolve_pick(s.scene->scene, s.frame.draws, s.probe_camera, *sample,
                                   s.probe_x, s.probe_y, s.probe_width, s.probe_height)};
}

const render::RenderTarget& Stage::hdr_target() const noexcept {
    return impl_->presenter.hdr_target();
}

const scene::Frame& Stage::frame() const noexcept {
    return impl_->frame;
}

const render::RenderStats& Stage::stats() const noexcept {
    return impl_->renderer.stats();
}

render::PassTimer& Stage::pass_timer() noexcept {
    return impl_->timer;
}

const LoadedScene& Stage::scene() const noexcept {
    return *impl_->scene;
}

const std::vector<int>& Stage::texture_layers() const noexcept {
    return impl_->texture_layers;
}

} // namespace orrery::stage
