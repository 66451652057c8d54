#pragma once
// The interactive cameras, as plain values and pure update functions so that tests can drive
// them without a window: the scene's own camera, an FPS fly camera and an orbit camera. Each
// produces the pose type of the scene's <camera> (scene::Camera), which FrameRequest::camera takes
// and scene::camera_frame() turns into matrices: the one conversion for every camera. Switching to
// the fly or orbit camera never jumps: the new controller starts from the current eye, view
// direction and up vector.

#include <glm/glm.hpp>

#include <orrery/scene/scene.hpp>

namespace orrery::stage {

/// A camera pose: eye (`position`), the point looked at (`look_at`), up, vertical field of view
/// and clip planes, as gluLookAt and gluPerspective take them.
using CameraPose = scene::Camera;

/// One frame of user input, already translated from keys and mouse.
struct CameraInput {
    glm::vec3 move{0.0f}; ///< right, up, forward; each in [-1, 1] (D/A, E/Q, W/S)
    glm::vec2 look{0.0f}; ///< mouse motion in pixels while looking (x right, y down)
    float zoom = 0.0f;    ///< scroll-wheel steps, positive towards the target
    float dt = 0.0f;      ///< seconds since the previous frame, >= 0
    bool fast = false;    ///< Shift: four times the speed
};

/// Direction on the sphere of view directions, measured in a frame tied to an up vector: yaw
/// about `up` from a reference direction, pitch towards `up`. Pitch stays within +-89 degrees so
/// that the view never flips over the pole.
class Heading {
public:
    Heading() = default;
    /// The heading whose direction is `forward` (normalised inside) for the up vector `up`.
    Heading(glm::vec3 forward, glm::vec3 up);
    [[nodiscard]] glm::vec3 forward() const;
    [[nodiscard]] glm::vec3 up() const { return up_; }
    /// Turns by the given angles in degrees (yaw to the right, pitch upwards).
    void turn(float yaw_degrees, float pitch_degrees);

    static constexpr float max_pitch_degrees = 89.0f;

private:
    glm::vec3 up_{0.0f, 1.0f, 0.0f};
    glm::vec3 reference_{0.0f, 0.0f, -1.0f}; // perpendicular to up_
    float yaw_ = 0.0f;                       // radians
    float pitch_ = 0.0f;                     // radians
};

/// FPS fly camera: W/S forward and back, A/D sideways, E/Q up and down along the up vector, mouse
/// to look around.
class FlyCamera {
public:
    /// Takes over `pose`: same eye, direction, up and lens; the distance to the target is kept as
    /// the focus distance (where an orbit camera started from this one will orbit).
    void start_from(const CameraPose& pose);
    void update(const CameraInput& input);
    [[nodiscard]] CameraPose pose() const;

    /// Movement speed in scene units per second. Precondition: > 0.
    void set_speed(float units_per_second);
    [[nodiscard]] float speed() const { return speed_; }
    /// Mouse sensitivity in degrees per pixel. Precondition: > 0.
    void set_sensitivity(float degrees_per_pixel);
    [[nodiscard]] float sensitivity() const { return sensitivity_; }

private:
    CameraPose lens_;
    glm::vec3 eye_{0.0f};
    Heading heading_;
    float focus_ = 1.0f;
    float speed_ = 10.0f;
    float sensitivity_ = 0.15f;
};

/// Orbit camera around a target point: mouse (or A/D, E/Q) turns around it, the wheel (or W/S)
/// moves towards it.
class OrbitCamera {
public:
    /// Takes over `pose`, orbiting its target at the current distance.
    void start_from(const CameraPose& pose);
    void update(const CameraInput& input);
    [[nodiscard]] CameraPose pose() const;
    [[nodiscard]] float distance() const { return distance_; }

    /// Degrees per second for the keys, and degrees per pixel for the mouse. Precondition: > 0.
    void set_sensitivity(float degrees_per_pixel);
    [[nodiscard]] float sensitivity() const { return sensitivity_; }

private:
    CameraPose lens_;
    glm::vec3 target_{0.0f};
    Heading heading_; // direction from the eye to the target
    float distance_ = 1.0f;
    float sensitivity_ = 0.3f;
};

enum class CameraMode { Scene, Fly, Orbit };
[[nodiscard]] const char* to_string(CameraMode mode);

/// The three cameras and which one is in use. The field of view is the rig's own (the menu changes
/// it for every mode); it starts as the scene's.
class CameraRig {
public:
    explicit CameraRig(const CameraPose& scene_camera);

    /// Switches controller. Fly and orbit start from the current pose, so the picture does not
    /// change; the scene mode shows the scene's camera again.
    void set_mode(CameraMode mode);
    [[nodiscard]] CameraMode mode() const { return mode_; }
    /// Replaces the scene's camera (after a reload); seen at once only in the scene mode.
    void set_scene_camera(const CameraPose& scene_camera);

    void update(const CameraInput& input);
    [[nodiscard]] CameraPose pose() const;

    void set_fov(float degrees); ///< Precondition: in (0, 180).
    [[nodiscard]] float fov() const { return fov_; }
    FlyCamera& fly() { return fly_; }
    OrbitCamera& orbit() { return orbit_; }

private:
    CameraMode mode_ = CameraMode::Scene;
    CameraPose scene_;
    FlyCamera fly_;
    OrbitCamera orbit_;
    float fov_ = 60.0f;
};

} // namespace orrery::stage
