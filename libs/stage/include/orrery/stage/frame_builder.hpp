#pragma once
// From an evaluated scene (scene::Frame) to what the renderer draws (render::FrameInput), and the
// one colour rule every colour of a scene file goes through on the way.

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include <orrery/render/renderer.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>
#include <orrery/stage/loaded_scene.hpp>

namespace orrery::stage {

/// The colour rule. A scene file's colours (materials and lights alike; libs/scene stores them as
/// the file's 0-255 values divided by 255) are display values: what the course's fixed-function
/// engine wrote to the screen. The renderer lights in linear light and encodes for the display at
/// the end, so each channel is decoded with the sRGB curve (IEC 61966-2-1). 0 and 1 stay 0 and 1:
/// a full-white light or a fully lit surface of colour c shows exactly c.
[[nodiscard]] glm::vec3 scene_color_to_linear(glm::vec3 display) noexcept;

/// What the user switched off.
struct FrameSwitches {
    bool textures = true;             ///< false: every draw untextured
    std::vector<bool> lights_enabled; ///< per Scene::lights entry; missing entries count as on
    /// Per Scene::lights entry: false drops the shadows of a light with `shadows="true"`; missing
    /// entries keep them.
    std::vector<bool> shadows_enabled;
};

/// Fills `out` (reusing its vectors) with `frame`: its camera (frame.camera's matrices), the
/// scene's lights (minus those switched off; shadows where the scene asks and the switches
/// allow), one DrawItem per Frame::draws entry, the curves as closed paths; every colour through
/// scene_color_to_linear() for the modern look, or as the file gives it (0-255 / 255) for the
/// course look (render::Look::Course lights with display values, as the course's fixed-function
/// engine did). `texture_layers` maps each
/// Scene::textures entry to its renderer layer. An unlit scene (no <lights>) gets no light and
/// no global ambient, so it shows only emissive colour; default_view() draws it as wireframe, as
/// the course's reference pictures do.
void build_frame_input(const scene::Frame& frame, const std::vector<int>& texture_layers,
                       const FrameSwitches& switches, render::FrameInput& out,
                       render::Look look = render::Look::Modern);

/// As above for a scene whose models have parts (LoadedScene::models, one per Scene::models
/// entry): each Frame::draws entry becomes one DrawItem per part of its model (mesh =
/// ModelPart::mesh). A part's material is the file's (display colours through
/// scene_color_to_linear(), a glTF's linear ones as they are) unless the <model> has a <color>
/// or the file defines none; its texture is the file's unless the <model> has a <texture>.
void build_frame_input(const scene::Frame& frame, std::span<const LoadedModel> models,
                       const std::vector<int>& texture_layers, const FrameSwitches& switches,
                       render::FrameInput& out, render::Look look = render::Look::Modern);

/// The renderer's material for `material` (a model file's): its colours in linear RGB (display
/// values decoded by scene_color_to_linear(), linear ones kept), shininess, alpha mode, opacity
/// and cutoff as the file says, no texture. For the course look the colours are display values
/// instead (linear ones encoded with render::linear_to_srgb()).
[[nodiscard]] render::Material file_material(const geometry::Material& material,
                                             render::Look look = render::Look::Modern) noexcept;

/// The views a scene starts with: wireframe for an unlit scene (the course's phase 1-3 pictures
/// are white wireframes), filled otherwise; level of detail on (render::ViewOptions::lod).
[[nodiscard]] render::ViewOptions default_view(const scene::Scene& scene);

} // namespace orrery::stage
