#include <orrery/stage/frame_builder.hpp>

#include <orrery/render/color.hpp>

namespace orrery::stage {

glm::vec3 scene_color_to_linear(glm::vec3 display) noexcept {
    return render::srgb_to_linear(display);
}

void build_frame_input(const scene::Frame& frame, const std::vector<int>& texture_layers,
                       const FrameSwitches& switches, render::FrameInput& out, render::Look look) {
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
        const render::LightColors colors{.ambient = color(l.ambient),
                                         .diffuse = color(l.diffuse),
                                         .specular = color(l.specular)};
        const render::Attenuation attenuation{
            .constant = l.constant, .linear = l.linear, .quadratic = l.quadratic};
        switch (l.type) {
        case scene::LightType::Point:
            out.point_lights.push_back(
                {.position = l.position, .colors = colors, .attenuation = attenuation});
            break;
        case scene::LightType::Directional:
            out.directional_lights.push_back({.direction = l.direction, .colors = colors});
            break;
        case scene::LightType::Spot:
            out.spot_lights.push_back({.position = l.position,
                                       .direction = l.direction,
                                       .inner_cutoff = l.cutoff_degrees,
                                       .outer_cutoff = l.outer_cutoff_degrees,
                                       .colors = colors,
                                       .attenuation = attenuation});
            break;
        }
    }
    out.draws.resize(frame.draws.size());
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const scene::Draw& d = frame.draws[i];
        render::DrawItem& item = out.draws[i];
        item.mesh = d.model;
        item.world = d.world;
        item.material = {.diffuse = color(d.material.diffuse),
                         .ambient = color(d.material.ambient),
                         .specular = color(d.material.specular),
                         .emissive = color(d.material.emissive),
                         .shininess = d.material.shininess,
                         .texture_layer =
                             switches.textures && d.texture ? texture_layers.at(*d.texture) : -1};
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
    return {.wireframe = !scene.lit};
}

} // namespace orrery::stage
