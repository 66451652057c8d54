#pragma once
// From an evaluated scene (scene::Frame) to what the renderer draws (render::FrameInput), and the
// one colour rule every colour of a scene file goes through on the way.

#include <vector>

#include <glm/vec3.hpp>

#include <orrery/render/renderer.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>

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
};

/// Fills `out` (reusing its vectors) with `frame`: its camera (frame.camera's matrices), the
/// scene's lights (minus those switched off), one DrawItem per Frame::draws entry, the curves as
/// closed paths; every colour through scene_color_to_linear() for the modern look, or as the
/// file gives it (0-255 / 255) for the course look (render::Look::Course lights with display
/// values, as the course's fixed-function engine did). `texture_layers` maps each
/// Scene::textures entry to its renderer layer. An unlit scene (no <lights>) gets no light and
/// no global ambient, so it shows only emissive colour; default_view() draws it as wireframe, as
/// the course's reference pictures do.
void build_frame_input(const scene::Frame& frame, const std::vector<int>& texture_layers,
                       const FrameSwitches& switches, render::FrameInput& out,
                       render::Look look = render::Look::Modern);

/// The views a scene starts with: wireframe for an unlit scene (the course's phase 1-3 pictures
/// are white wireframes), filled otherwise.
[[nodiscard]] render::ViewOptions default_view(const scene::Scene& scene);

} // namespace orrery::stage
