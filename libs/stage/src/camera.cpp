#include <orrery/stage/camera.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <orrery/geometry/result.hpp>

namespace orrery::stage {

namespace {

void require_positive(const char* function, const char* what, float value) {
    if (!(value > 0.0f) || !std::isfinite(value)) {
        throw PreconditionError(
            fmt::format("stage::{}(): expected {} > 0, got {}", function, what, value));
    }
}

// Any unit vector perpendicular to `u`.
glm::vec3 perpendicular(glm::vec3 u) {
    const glm::vec3 axis = std::abs(u.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(u, axis));
}

glm::vec3 safe_normalize(glm::vec3 v, glm::vec3 fallback) {
    const float length = glm::length(v);
    return length > 1e-12f ? v / length : fallback;
}

} // namespace

Heading::Heading(glm::vec3 forward, glm::vec3 up) {
    up_ = safe_normalize(up, glm::vec3(0, 1, 0));
    const glm::vec3 f = safe_normalize(forward, perpendicular(up_));
    const float max_pitch = glm::radians(max_pitch_degrees);
    pitch_ =
        std::clamp(std::asin(std::clamp(glm::dot(f, up_), -1.0f, 1.0f)), -max_pitch, max_pitch);
    // Yaw is measured from the forward direction's own horizontal part, so the starting heading
    // reproduces `forward` exactly (up to the pitch limit).
    reference_ = safe_normalize(f - glm::dot(f, up_) * up_, perpendicular(up_));
    yaw_ = 0.0f;
}

glm::vec3 Heading::forward() const {
    const glm::vec3 right = glm::cross(reference_, up_);
    const glm::vec3 horizontal = std::cos(yaw_) * reference_ + std::sin(yaw_) * right;
    return glm::normalize(std::cos(pitch_) * horizontal + std::sin(pitch_) * up_);
}

void Heading::turn(float yaw_degrees, float pitch_degrees) {
    const float max_pitch = glm::radians(max_pitch_degrees);
    yaw_ = std::remainder(yaw_ + glm::radians(yaw_degrees), 2.0f * glm::pi<float>());
    pitch_ = std::clamp(pitch_ + glm::radians(pitch_degrees), -max_pitch, max_pitch);
}

void FlyCamera::start_from(const CameraPose& pose) {
    lens_ = pose;
    eye_ = pose.position;
    heading_ = Heading(pose.look_at - pose.position, pose.up);
    focus_ = std::max(glm::length(pose.look_at - pose.position), 1e-3f);
}

void FlyCamera::update(const CameraInput& input) {
    heading_.turn(input.look.x * sensitivity_, -input.look.y * sensitivity_);
    // The wheel changes the speed in steps of 25 %, the usual fly-camera convention.
    if (input.zoom != 0.0f) {
        speed_ = std::clamp(speed_ * std::pow(1.25f, input.zoom), 1e-3f, 1e6f);
    }
    const glm::vec3 forward = heading_.forward();
    const glm::vec3 up = heading_.up();
    const glm::vec3 right = glm::normalize(glm::cross(forward, up));
    const float step = speed_ * input.dt * (input.fast ? 4.0f : 1.0f);
    eye_ += (right * input.move.x + up * input.move.y + forward * input.move.z) * step;
}

CameraPose FlyCamera::pose() const {
    CameraPose p = lens_;
    p.position = eye_;
    p.look_at = eye_ + heading_.forward() * focus_;
    p.up = heading_.up();
    return p;
}

void FlyCamera::set_speed(float units_per_second) {
    require_positive("FlyCamera::set_speed", "speed", units_per_second);
    speed_ = units_per_second;
}

void FlyCamera::set_sensitivity(float degrees_per_pixel) {
    require_positive("FlyCamera::set_sensitivity", "sensitivity", degrees_per_pixel);
    sensitivity_ = degrees_per_pixel;
}

void OrbitCamera::start_from(const CameraPose& pose) {
    lens_ = pose;
    target_ = pose.look_at;
    heading_ = Heading(pose.look_at - pose.position, pose.up);
    distance_ = std::max(glm::length(pose.look_at - pose.position), 1e-3f);
}

void OrbitCamera::update(const CameraInput& input) {
    // Keys turn at 200 pixels' worth of mouse motion per second.
    const float key_rate = 200.0f * input.dt * (input.fast ? 4.0f : 1.0f);
    heading_.turn((input.look.x + input.move.x * key_rate) * sensitivity_,
                  (-input.look.y + input.move.y * key_rate) * sensitivity_);
    // W/S and the wheel move towards or away from the target geometrically, so the target is
    // never reached or passed.
    distance_ *= std::pow(0.85f, input.zoom) *
                 std::exp(-input.move.z * input.dt * (input.fast ? 4.0f : 1.0f));
    distance_ = std::clamp(distance_, 1e-3f, 1e7f);
}

CameraPose OrbitCamera::pose() const {
    CameraPose p = lens_;
    p.look_at = target_;
    p.position = target_ - heading_.forward() * distance_;
    p.up = heading_.up();
    return p;
}

void OrbitCamera::set_sensitivity(float degrees_per_pixel) {
    require_positive("OrbitCamera::set_sensitivity", "sensitivity", degrees_per_pixel);
    sensitivity_ = degrees_per_pixel;
}

const char* to_string(CameraMode mode) {
    switch (mode) {
    case CameraMode::Scene:
        return "scene";
    case CameraMode::Fly:
        return "fly";
    case CameraMode::Orbit:
        return "orbit";
    }
    return "?";
}

CameraRig::CameraRig(const CameraPose& scene_camera) : scene_(scene_camera) {
    fov_ = scene_camera.fov_degrees;
    fly_.start_from(scene_camera);
    orbit_.start_from(scene_camera);
}

void CameraRig::set_mode(CameraMode mode) {
    if (mode == mode_) {
        return;
    }
    const CameraPose current = pose();
    if (mode == CameraMode::Fly) {
        fly_.start_from(current);
    } else if (mode == CameraMode::Orbit) {
        orbit_.start_from(current);
    }
    mode_ = mode;
}

void CameraRig::set_scene_camera(const CameraPose& scene_camera) {
    scene_ = scene_camera;
}

void CameraRig::update(const CameraInput& input) {
    if (!(input.dt >= 0.0f)) {
        throw PreconditionError(
            fmt::format("stage::CameraRig::update(): expected dt >= 0, got {}", input.dt));
    }
    if (mode_ == CameraMode::Fly) {
        fly_.update(input);
    } else if (mode_ == CameraMode::Orbit) {
        orbit_.update(input);
    }
}

CameraPose CameraRig::pose() const {
    CameraPose p = mode_ == CameraMode::Fly     ? fly_.pose()
                   : mode_ == CameraMode::Orbit ? orbit_.pose()
                                                : scene_;
    p.fov_degrees = fov_;
    return p;
}

void CameraRig::set_fov(float degrees) {
    if (!(degrees > 0.0f && degrees < 180.0f)) {
        throw PreconditionError(fmt::format(
            "stage::CameraRig::set_fov(): expected a field of view in (0, 180) degrees, got {}",
            degrees));
    }
    fov_ = degrees;
}

} // namespace orrery::stage
