#include <orrery/stage/frame_builder.hpp>

#include <orrery/render/color.hpp>

namespace orrery::stage {

glm::vec3 scene_color_to_linear(glm::vec3 display) noexcept {
    return render::srgb_to_linear(display);
}

render::Material file_material(const geometry::Material& m, render::Look look) noexcept {
    const bool display = look == render::Look::Course;
    const auto color = [&](glm::vec3 c) {
        if (display) {
            return m.linear ? render::linear_to_srgb(c) : c;
        }
        return m.linear ? c : scene_color_to_linear(c);
    };
    return {.diffuse = color(m.diffuse),
            .ambient = color(m.ambient),
            .specular = color(m.specular),
            .emissive = color(m.emissive),
            .shininess = m.shininess,
            .texture_layer = -1,
            .alpha_mode = m.alpha_mode,
            .opacity = m.opacity,
            .alpha_cutoff = m.alpha_cutoff};
}

namespace {

// The XML's material: linear colours for the modern look, display values for the course look.
render::Material xml_material(const scene::Material& m, render::Look look) noexcept {
    const bool display = look == render::Look::Course;
    const auto color = [display](glm::vec3 c) { return display ? c : scene_color_to_linear(c); };
    return {.diffuse = color(m.diffuse),
            .ambient = color(m.ambient),
            .specular = color(m.specular),
            .emissive = color(m.emissive),
            .shininess = m.shininess,
            .texture_layer = -1};
}

// Both overloads: without `models` every model is one part, mesh = model index (a scene whose
// models are all one mesh, as the tests and benchmarks build them by hand).
void build(const scene::Frame& frame, const std::span<const LoadedModel>* models,
           const std::vector<int>& texture_layers, const FrameSwitches& switches,
           render::FrameInput& out, render::Look look) {
    const bool display = look == render::Look::Course;
    const auto color = [display](glm::vec3 c) { return display ? c : scene_color_to_linear(c); };
    out.camera = {.view = frame.camera.view, .projection = frame.camera.projection};
    out.ambient_light = frame.lit ? frame.global_ambient : glm::vec3(0.0f);
    out.point_lights.clear();
    out.directional_lights.clear();
    out.spot_lights.clear();
    for (std::size_t i = 0; i < frame.lights.size(); ++i) {
        if (i < switches.lights_enabled.size() && !switches.lights_enabled[i]) {
            continue;
        }
        const scene::Light& l = frame.lights[i];
        const bool shadows =
            l.shadows && (i >= switches.shadows_enabled.size() || switches.shadows_enabled[i]);
        const render::LightColors colors{.ambient = color(l.ambient),
                                         .diffuse = color(l.diffuse),
                                         .specular = color(l.specular)};
        const render::Attenuation attenuation{
            .constant = l.constant, .linear = l.linear, .quadratic = l.quadratic};
        switch (l.type) {
        case scene::LightType::Point:
            out.point_lights.push_back({.position = l.position,
                                        .colors = colors,
                                        .attenuation = attenuation,
                                        .shadows = shadows});
            break;
        case scene::LightType::Directional:
            out.directional_lights.push_back(
                {.direction = l.direction, .colors = colors, .shadows = shadows});
            break;
        case scene::LightType::Spot:
            out.spot_lights.push_back({.position = l.position,
                                       .direction = l.direction,
                                       .inner_cutoff = l.cutoff_degrees,
                                       .outer_cutoff = l.outer_cutoff_degrees,
                                       .colors = colors,
                                       .attenuation = attenuation,
                                       .shadows = shadows});
            break;
        }
    }
    const auto layer = [&](std::optional<std::uint32_t> texture) {
        return switches.textures && texture ? texture_layers.at(*texture) : -1;
    };
    if (models == nullptr) {
        out.draws.resize(frame.draws.size());
        for (std::size_t i = 0; i < frame.draws.size(); ++i) {
            const scene::Draw& d = frame.draws[i];
            render::DrawItem& item = out.draws[i];
            item.mesh = d.model;
            item.world = d.world;
            item.material = xml_material(d.material, look);
            item.material.texture_layer = layer(d.texture);
        }
    } else {
        out.draws.clear();
        for (std::size_t i = 0; i < frame.draws.size(); ++i) {
            const scene::Draw& d = frame.draws[i];
            for (const ModelPart& part : (*models)[d.model].parts) {
                render::DrawItem& item = out.draws.emplace_back();
                item.mesh = part.mesh;
                item.world = d.world;
                // Every part of one model is one object for picking: Frame::draws index + 1.
                item.id = static_cast<std::uint32_t>(i + 1);
                const bool own_material = !d.color_given && part.material.defined;
                item.material = own_material ? file_material(part.material, look)
                                             : xml_material(d.material, look);
                item.material.texture_layer = layer(d.texture ? d.texture : part.texture);
                item.material.emissive_layer = own_material ? layer(part.emissive_texture) : -1;
            }
        }
    }
    out.paths.resize(frame.curves.size());
    for (std::size_t i = 0; i < frame.curves.size(); ++i) {
        const scene::CurvePath& c = frame.curves[i];
        const auto first = frame.curve_points.begin() + c.first;
        out.paths[i].points.assign(first, first + c.count);
        out.paths[i].closed = true;
    }
}

} // namespace

void build_frame_input(const scene::Frame& frame, const std::vector<int>& texture_layers,
                       const FrameSwitches& switches, render::FrameInput& out, render::Look look) {
    build(frame, nullptr, texture_layers, switches, out, look);
}

void build_frame_input(const scene::Frame& frame, std::span<const LoadedModel> models,
                       const std::vector<int>& texture_layers, const FrameSwitches& switches,
                       render::FrameInput& out, render::Look look) {
    build(frame, &models, texture_layers, switches, out, look);
}

render::ViewOptions default_view(const scene::Scene& scene) {
    return {.wireframe = !scene.lit, .lod = true};
}

} // namespace orrery::stage
