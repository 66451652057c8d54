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
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        (void)renderer->add_mesh(scene.meshes[i], scene.scene.models[i].file);
    }
    std::vector<int> layers;
    layers.reserve(scene.textures.size());
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        layers.push_back(renderer->add_texture(scene.textures[i], scene.scene.textures[i].file));
    }
    auto presenter = Presenter::create(width, height);
    if (!presenter) {
        return presenter.error();
    }
    return Stage(
        std::unique_ptr<Impl>(new Impl{&scene,
                                       std::move(*renderer),
                                       std::move(layers),
                                       std::move(*presenter),
                                       scene::EvaluationPlan(scene.scene, {.curves = false}),
                                       {},
                                       {}}));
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
    scene::evaluate_into(scene, s.plan, request.time, s.frame,
                         {.curves = view.paths, .aspect = aspect});
    if (request.camera) {
        s.frame.camera = scene::camera_frame(*request.camera, aspect);
    }
    build_frame_input(s.frame, s.texture_layers, request.switches, s.input, view.look);
    if (Status drawn = s.renderer.render(s.input, view, s.presenter.hdr_target()); !drawn) {
        // Loading checked the renderer's limits, so this is rare; name the scene at least.
        return Error{scene.source.string(), 0, drawn.error().describe()};
    }
    if (view.look == render::Look::Course) {
        return s.presenter.present_display(destination);
    }
    return s.presenter.present(request.post, destination);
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

const LoadedScene& Stage::scene() const noexcept {
    return *impl_->scene;
}

const std::vector<int>& Stage::texture_layers() const noexcept {
    return impl_->texture_layers;
}

} // namespace orrery::stage
