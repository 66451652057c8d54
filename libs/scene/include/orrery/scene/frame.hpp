#pragma once
// A scene evaluated at one instant: everything a renderer needs to draw it, flattened.
// evaluate() is pure: the frame at time t depends on the scene and t alone.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <orrery/scene/curve.hpp>
#include <orrery/scene/scene.hpp>

namespace orrery::scene {

/// A camera ready to draw with: its pose (the scene's `<camera>`, or the pose an interactive
/// camera produced) and the matrices made from it. OpenGL clip conventions (right-handed eye space
/// looking down −Z, depth in [−1, 1]): view = lookAt(position, look_at, up), projection =
/// perspective(fov, aspect, near, far).
struct CameraFrame {
    Camera pose;
    float aspect = 1.0F; ///< width / height the projection was made for
    glm::mat4 view{1.0F};
    glm::mat4 projection{1.0F};
};

/// The one conversion from a camera pose to matrices, used for the scene's camera (evaluate())
/// and for every interactive camera alike. Precondition: aspect > 0 and finite.
[[nodiscard]] CameraFrame camera_frame(const Camera& pose, float aspect);

/// One model to draw.
struct Draw {
    std::uint32_t model = 0;              ///< index into Scene::models
    std::optional<std::uint32_t> texture; ///< index into Scene::textures
    glm::mat4 world{1.0F};                ///< object → world
    Material material;
    bool color_given = false;   ///< ModelInstance::color_given: `material` overrides the file's
    std::uint32_t node = 0;     ///< index into Scene::nodes of the group that holds the model
    std::uint32_t instance = 0; ///< index into Scene::instances (its line, for messages)
};

/// The world-space samples of one timed translate's loop (draw as a closed line loop).
struct CurvePath {
    std::uint32_t node = 0;  ///< the group whose <transform> holds the curve
    std::uint32_t first = 0; ///< Frame::curve_points[first, first + count)
    std::uint32_t count = 0;
};

/// A scene at one instant.
struct Frame {
    double time = 0.0;
    CameraFrame camera;
    bool lit = false;                  ///< Scene::lit: false means draw without lighting
    glm::vec3 global_ambient{1.0F};    ///< the course's GL_LIGHT_MODEL_AMBIENT (white)
    std::vector<Light> lights;         ///< world space (the dialect has no light transforms)
    std::vector<Draw> draws;           ///< pre-order, then document order within a group
    std::vector<glm::mat4> node_world; ///< world matrix of every Scene::nodes entry
    std::vector<CurvePath> curves;     ///< one per timed translate, in document order
    std::vector<glm::vec3> curve_points;
};

struct EvaluateOptions {
    bool curves = true;                ///< fill Frame::curves and Frame::curve_points
    std::uint32_t curve_samples = 100; ///< points per loop, evenly spaced in the lap parameter
    /// width / height for the projection; 0 = the scene's <window> (set it when rendering to a
    /// target of another shape, e.g. `--size` or a resized window)
    float aspect = 0.0F;
    /// How `align` orients objects along their curves (the course look: AlignRule::CarriedUp).
    AlignOptions align{};
};

/// The scene at time t (seconds; any finite value, negative runs the animation backwards; a
/// non-finite t evaluates as t = 0 for the animated transforms).
[[nodiscard]] Frame evaluate(const Scene& scene, double t, const EvaluateOptions& options = {});

/// As evaluate(), writing into `out` and reusing its buffers (no allocation once they are big
/// enough): for render loops and benchmarks.
void evaluate_into(const Scene& scene, double t, Frame& out, const EvaluateOptions& options = {});

} // namespace orrery::scene
