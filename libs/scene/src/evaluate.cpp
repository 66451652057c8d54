#include <orrery/scene/frame.hpp>

#include <fmt/format.h>

#include <cmath>
#include <string>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include <orrery/scene/curve.hpp>
#include <orrery/scene/plan.hpp>

namespace orrery::scene {

namespace {

CameraFrame evaluate_camera(const Scene& scene, float aspect_override) {
    const float aspect = aspect_override > 0.0F ? aspect_override
                                                : static_cast<float>(scene.window.width) /
                                                      static_cast<float>(scene.window.height);
    return camera_frame(scene.camera, aspect);
}

void sample_curve(const CurveTranslate& curve, const glm::mat4& base, std::uint32_t samples,
                  std::vector<glm::vec3>& out) {
    for (std::uint32_t k = 0; k < samples; ++k) {
        const double laps = static_cast<double>(k) / static_cast<double>(samples);
        const glm::vec3 p = catmull_rom_loop(curve.points, laps).position;
        out.push_back(glm::vec3(base * glm::vec4(p, 1.0F)));
    }
}

// What both evaluate_into()s fill the same way: everything but the nodes.
void evaluate_globals(const Scene& scene, double t, Frame& out, const EvaluateOptions& options) {
    out.time = t;
    out.camera = evaluate_camera(scene, options.aspect);
    out.lit = scene.lit;
    out.global_ambient = glm::vec3(1.0F);
    out.lights.assign(scene.lights.begin(), scene.lights.end());
}

} // namespace

CameraFrame camera_frame(const Camera& pose, float aspect) {
    if (!(aspect > 0.0F) || !std::isfinite(aspect)) {
        throw PreconditionError(
            fmt::format("scene::camera_frame(): expected a finite aspect > 0, got {}", aspect));
    }
    return {.pose = pose,
            .aspect = aspect,
            .view = glm::lookAt(pose.position, pose.look_at, pose.up),
            .projection =
                glm::perspective(glm::radians(pose.fov_degrees), aspect, pose.z_near, pose.z_far)};
}

void evaluate_into(const Scene& scene, double t, Frame& out, const EvaluateOptions& options) {
    evaluate_globals(scene, t, out, options);
    out.draws.clear();
    out.curves.clear();
    out.curve_points.clear();
    out.node_world.resize(scene.nodes.size());

    // Nodes are in pre-order, so every parent's world matrix is final before its children are
    // reached: one forward pass, no recursion and no stack, whatever the nesting depth.
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const Node& node = scene.nodes[i];
        glm::mat4 m = node.parent == no_parent ? glm::mat4(1.0F) : out.node_world[node.parent];
        for (const TransformOp& op : scene.ops_of(node)) {
            if (options.curves && options.curve_samples > 0) {
                if (const auto* curve = std::get_if<CurveTranslate>(&op)) {
                    CurvePath path;
                    path.node = static_cast<std::uint32_t>(i);
                    path.first = static_cast<std::uint32_t>(out.curve_points.size());
                    path.count = options.curve_samples;
                    sample_curve(*curve, m, options.curve_samples, out.curve_points);
                    out.curves.push_back(path);
                }
            }
            m = m * op_matrix(op, t, options.align);
        }
        out.node_world[i] = m;
        for (std::uint32_t k = 0; k < node.instance_count; ++k) {
            const ModelInstance& instance = scene.instances[node.first_instance + k];
            Draw draw;
            draw.instance = node.first_instance + k;
            draw.model = instance.model;
            draw.texture = instance.texture;
            draw.world = m;
            draw.material = instance.material;
            draw.color_given = instance.color_given;
            draw.node = static_cast<std::uint32_t>(i);
            out.draws.push_back(draw);
        }
    }
}

void evaluate_into(const Scene& scene, const EvaluationPlan& plan, double t, Frame& out,
                   const EvaluateOptions& options) {
    plan.check(scene);
    evaluate_globals(scene, t, out, options);
    plan.evaluate_nodes(scene, t, out, options);
}

Frame evaluate(const Scene& scene, double t, const EvaluateOptions& options) {
    Frame frame;
    evaluate_into(scene, t, frame, options);
    return frame;
}

} // namespace orrery::scene
