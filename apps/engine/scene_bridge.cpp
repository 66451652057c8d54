#include "scene_bridge.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <orrery/render/color.hpp>
#include <orrery/scene/models.hpp>

namespace orrery::engine {

Result<LoadedScene> load_scene_and_models(const std::filesystem::path& xml) {
    auto scene = scene::load_scene(xml);
    if (!scene) {
        return scene.error();
    }
    auto models = scene::load_models(*scene);
    if (!models.ok()) {
        return models.errors.front();
    }
    return LoadedScene{std::move(*scene), std::move(models.meshes)};
}

Result<GpuScene> upload_scene(const LoadedScene& loaded, const render::RendererOptions& options) {
    auto renderer = render::Renderer::create(options);
    if (!renderer) {
        return renderer.error();
    }
    GpuScene gpu{std::move(*renderer), {}};
    for (std::size_t i = 0; i < loaded.meshes.size(); ++i) {
        (void)gpu.renderer.add_mesh(loaded.meshes[i], loaded.scene.models[i].file);
    }
    for (const scene::FileEntry& texture : loaded.scene.textures) {
        auto layer = gpu.renderer.add_texture(texture.path);
        if (!layer) {
            return Error{loaded.scene.source.string(), texture.line, layer.error().describe()};
        }
        gpu.texture_layers.push_back(*layer);
    }
    return gpu;
}

void build_frame_input(const scene::Frame& frame, const GpuScene& gpu, const render::Camera& camera,
                       const FrameSwitches& switches, render::FrameInput& out) {
    using render::srgb_to_linear;
    out.camera = camera;
    out.ambient_light = frame.lit ? frame.global_ambient : glm::vec3(0.0f);
    out.point_lights.clear();
    out.directional_lights.clear();
    out.spot_lights.clear();
    for (std::size_t i = 0; i < frame.lights.size(); ++i) {
        if (i < switches.lights_enabled.size() && !switches.lights_enabled[i]) {
            continue;
        }
        const scene::Light& l = frame.lights[i];
        const render::LightColors colors{l.ambient, l.diffuse, l.specular};
        const render::Attenuation attenuation{l.constant, l.linear, l.quadratic};
        switch (l.type) {
        case scene::LightType::point:
            out.point_lights.push_back({l.position, colors, attenuation});
            break;
        case scene::LightType::directional:
            out.directional_lights.push_back({l.direction, colors});
            break;
        case scene::LightType::spot:
            out.spot_lights.push_back({l.position, l.direction, l.cutoff_degrees,
                                       l.outer_cutoff_degrees, colors, attenuation});
            break;
        }
    }
    out.draws.resize(frame.draws.size());
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const scene::Draw& d = frame.draws[i];
        render::DrawItem& item = out.draws[i];
        item.mesh = d.model;
        item.world = d.world;
        // The scene file's 0-255 colours are display values (what fixed-function GL showed);
        // the renderer lights in linear light and encodes sRGB at the end.
        item.material.diffuse = srgb_to_linear(d.material.diffuse);
        item.material.ambient = srgb_to_linear(d.material.ambient);
        item.material.specular = srgb_to_linear(d.material.specular);
        item.material.emissive = srgb_to_linear(d.material.emissive);
        item.material.shininess = d.material.shininess;
        item.material.texture_layer =
            switches.textures && d.texture ? gpu.texture_layers.at(*d.texture) : -1;
    }
    out.paths.resize(frame.curves.size());
    for (std::size_t i = 0; i < frame.curves.size(); ++i) {
        const scene::CurvePath& c = frame.curves[i];
        const auto first = frame.curve_points.begin() + c.first;
        out.paths[i].points.assign(first, first + c.count);
        out.paths[i].closed = true;
    }
}

render::ViewOptions default_view(const scene::Scene& scene) {
    render::ViewOptions view;
    view.wireframe = !scene.lit;
    return view;
}

Result<Presenter> Presenter::create(int width, int height) {
    Presenter p;
    auto srgb = render::SrgbResolve::create();
    if (!srgb) {
        return srgb.error();
    }
    p.srgb_.emplace(std::move(*srgb));
#if ORRERY_ENGINE_POSTFX
    auto pipeline = postfx::Pipeline::create(width, height);
    if (!pipeline) {
        return pipeline.error();
    }
    p.pipeline_.emplace(std::move(*pipeline));
#endif
    if (auto sized = p.resize(width, height); !sized) {
        return sized.error();
    }
    return p;
}

Status Presenter::resize(int width, int height) {
    if (hdr_.width() == width && hdr_.height() == height) {
        return Ok{};
    }
    render::RenderTargetDesc desc;
    desc.width = width;
    desc.height = height;
    desc.label = "scene HDR colour";
    auto hdr = render::RenderTarget::create(desc);
    if (!hdr) {
        return hdr.error();
    }
    hdr_ = std::move(*hdr);
#if ORRERY_ENGINE_POSTFX
    return pipeline_->resize(width, height);
#else
    return Ok{};
#endif
}

Status Presenter::present(const PostProcessing* post, unsigned destination) {
#if ORRERY_ENGINE_POSTFX
    if (post != nullptr) {
        return pipeline_->apply(*post, hdr_, destination);
    }
#else
    (void)post;
#endif
    return srgb_->resolve(hdr_, destination, hdr_.width(), hdr_.height());
}

OffscreenRenderer::OffscreenRenderer(const LoadedScene& loaded, GpuScene gpu, Presenter presenter,
                                     render::RenderTarget display)
    : loaded_(&loaded), gpu_(std::move(gpu)), presenter_(std::move(presenter)),
      display_(std::move(display)) {}

Result<OffscreenRenderer> OffscreenRenderer::create(const LoadedScene& loaded, int width,
                                                    int height) {
    auto gpu = upload_scene(loaded);
    if (!gpu) {
        return gpu.error();
    }
    auto presenter = Presenter::create(width, height);
    if (!presenter) {
        return presenter.error();
    }
    render::RenderTargetDesc desc;
    desc.width = width;
    desc.height = height;
    desc.colors = {render::ColorFormat::Rgba8};
    desc.depth = false;
    desc.label = "offscreen display colour";
    auto display = render::RenderTarget::create(desc);
    if (!display) {
        return display.error();
    }
    return OffscreenRenderer(loaded, std::move(*gpu), std::move(*presenter), std::move(*display));
}

Status OffscreenRenderer::draw(double t, const PostProcessing* post) {
    const scene::Scene& s = loaded_->scene;
    scene::evaluate_into(s, t, frame_);
    build_frame_input(frame_, gpu_, scene_camera(s, display_.width(), display_.height()),
                      FrameSwitches{}, input_);
    if (auto drawn = gpu_.renderer.render(input_, default_view(s), presenter_.hdr_target());
        !drawn) {
        return drawn.error();
    }
    return presenter_.present(post, display_.framebuffer());
}

render::Image OffscreenRenderer::read() const {
    return display_.read_rgba8();
}

Result<render::Image> render_offscreen(const LoadedScene& loaded, double t, int width, int height,
                                       const PostProcessing* post) {
    auto renderer = OffscreenRenderer::create(loaded, width, height);
    if (!renderer) {
        return renderer.error();
    }
    if (auto drawn = renderer->draw(t, post); !drawn) {
        return drawn.error();
    }
    return renderer->read();
}

render::Camera scene_camera(const scene::Scene& scene, int width, int height) {
    const scene::Camera& c = scene.camera;
    return {glm::lookAt(c.position, c.look_at, c.up),
            glm::perspective(glm::radians(c.fov_degrees),
                             static_cast<float>(width) / static_cast<float>(height), c.z_near,
                             c.z_far)};
}

} // namespace orrery::engine
