#pragma once
// What is under a pixel: the renderer's object id and depth (render::PixelSample) turned back into
// the scene's terms (the draw, its group, its model, its line in the XML) and a world position.
// Pure functions of the frame that was drawn; Stage::pick() and Stage::request_pick() use them.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <orrery/render/pixel_probe.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>

namespace orrery::stage {

/// An object under a pixel.
struct PickHit {
    std::size_t draw = 0;    ///< index into scene::Frame::draws (and render::FrameInput::draws)
    std::uint32_t node = 0;  ///< index into Scene::nodes of the group holding the model
    std::uint32_t model = 0; ///< index into Scene::models
    int line = 0;            ///< the <model> element's line in the XML
    float depth = 1.0f;      ///< window-space depth in [0, 1]
    float view_depth = 0.0f; ///< distance in front of the eye along the view axis, scene units
    glm::vec3 world{0.0f};   ///< the point of the surface hit, world space
};

/// The world point drawn at `pixel` (x right from the left edge, y down from the top, in pixels;
/// the centre of pixel (i, j) is (i + 0.5, j + 0.5)) of a width x height picture at window depth
/// `depth`, for the camera `view` and `projection` (OpenGL clip conventions).
[[nodiscard]] glm::vec3 unproject(glm::vec2 pixel, float depth, int width, int height,
                                  const glm::mat4& view, const glm::mat4& projection);

/// The hit a sample of pixel (x, y) of a width x height picture stands for, the picture showing
/// `draws` (a scene::Frame's) through `camera`; empty for the background (render::no_object) or an
/// id naming none of `draws`.
[[nodiscard]] std::optional<PickHit> resolve_pick(const scene::Scene& scene,
                                                  const std::vector<scene::Draw>& draws,
                                                  const scene::CameraFrame& camera,
                                                  const render::PixelSample& sample, int x, int y,
                                                  int width, int height);

} // namespace orrery::stage
