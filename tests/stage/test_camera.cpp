#include <orrery/stage/camera.hpp>

#include <doctest/doctest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/scene/frame.hpp>

using namespace orrery::stage;
using orrery::scene::camera_frame;

namespace {

// The view matrices of two poses are the same picture when they agree to float rounding (the
// controllers rebuild the direction from angles, so exact equality is not expected).
bool same_view(const CameraPose& a, const CameraPose& b, float tolerance = 1e-4f) {
    const glm::mat4 va = camera_frame(a, 1.0f).view;
    const glm::mat4 vb = camera_frame(b, 1.0f).view;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (std::abs(va[c][r] - vb[c][r]) > tolerance) {
                return false;
            }
        }
    }
    return a.fov_degrees == b.fov_degrees;
}

bool near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-4f) {
    return glm::length(a - b) <= tolerance;
}

CameraPose scene_camera() {
    CameraPose p;
    p.position = {10.0f, 20.0f, 8.0f}; // test_3_1's camera
    p.look_at = {0.0f, 0.0f, 0.0f};
    p.up = {0.0f, 1.0f, 0.0f};
    p.fov_degrees = 60.0f;
    return p;
}

glm::vec3 forward(const CameraPose& p) {
    return glm::normalize(p.look_at - p.position);
}

} // namespace

TEST_CASE("a pose's matrices (scene::camera_frame) are gluLookAt and gluPerspective") {
    const CameraPose p = scene_camera();
    const glm::mat4 view = camera_frame(p, 2.0f).view;
    // The eye maps to the origin and the target onto the negative z axis.
    CHECK(near(glm::vec3(view * glm::vec4(p.position, 1.0f)), glm::vec3(0.0f)));
    const glm::vec3 target = glm::vec3(view * glm::vec4(p.look_at, 1.0f));
    CHECK(near(target, glm::vec3(0.0f, 0.0f, -glm::length(p.position))));
    const glm::mat4 projection = camera_frame(p, 2.0f).projection;
    CHECK(projection[1][1] == doctest::Approx(1.0f / std::tan(glm::radians(30.0f))));
    CHECK(projection[0][0] == doctest::Approx(projection[1][1] / 2.0f));
    CHECK_THROWS_AS((void)camera_frame(p, 0.0f), orrery::PreconditionError);
}

TEST_CASE("heading reproduces its direction and limits pitch") {
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    const glm::vec3 f = glm::normalize(glm::vec3(1.0f, -2.0f, 3.0f));
    Heading h(f, up);
    CHECK(near(h.forward(), f));
    h.turn(0.0f, 200.0f); // far past straight up
    CHECK(glm::degrees(std::asin(glm::dot(h.forward(), up))) ==
          doctest::Approx(Heading::max_pitch_degrees).epsilon(1e-4));
    // Looking straight along the up vector has no horizontal part: still a valid unit direction.
    const Heading degenerate(up, up);
    CHECK(glm::length(degenerate.forward()) == doctest::Approx(1.0f));
    CHECK_FALSE(std::isnan(degenerate.forward().x));
}

TEST_CASE("fly camera: starting from a pose does not move the picture") {
    FlyCamera fly;
    fly.start_from(scene_camera());
    CHECK(same_view(fly.pose(), scene_camera()));

    // A tilted up vector (the scene says z is up) is kept, not replaced by +y.
    CameraPose z_up = scene_camera();
    z_up.up = {0.0f, 0.0f, 1.0f};
    fly.start_from(z_up);
    CHECK(same_view(fly.pose(), z_up));
}

TEST_CASE("fly camera: WASD moves along the view, speed and Shift scale it") {
    FlyCamera fly;
    fly.start_from(scene_camera());
    fly.set_speed(5.0f);
    const glm::vec3 start = fly.pose().position;
    const glm::vec3 f = forward(scene_camera());

    CameraInput w;
    w.move = {0.0f, 0.0f, 1.0f};
    w.dt = 0.5f;
    fly.update(w);
    CHECK(near(fly.pose().position, start + f * 2.5f));
    CHECK(near(forward(fly.pose()), f)); // moving does not turn

    CameraInput d = w;
    d.move = {1.0f, 0.0f, 0.0f};
    d.fast = true;
    fly.update(d);
    const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0.0f, 1.0f, 0.0f)));
    CHECK(near(fly.pose().position, start + f * 2.5f + right * 10.0f));

    CHECK_THROWS_AS(fly.set_speed(0.0f), orrery::PreconditionError);
    CHECK_THROWS_AS(fly.set_speed(-1.0f), orrery::PreconditionError);
}

TEST_CASE("fly camera: the mouse turns right and up by sensitivity degrees per pixel") {
    CameraPose p;
    p.position = {0.0f, 0.0f, 0.0f};
    p.look_at = {0.0f, 0.0f, -1.0f};
    FlyCamera fly;
    fly.start_from(p);
    fly.set_sensitivity(0.1f);

    CameraInput look;
    look.look = {900.0f, 0.0f}; // 90 degrees to the right: from -z to +x
    fly.update(look);
    CHECK(near(forward(fly.pose()), glm::vec3(1.0f, 0.0f, 0.0f)));

    look.look = {0.0f, -300.0f}; // mouse up 300 px: 30 degrees upwards
    fly.update(look);
    const glm::vec3 expected(std::cos(glm::radians(30.0f)), std::sin(glm::radians(30.0f)), 0.0f);
    CHECK(near(forward(fly.pose()), expected));
    CHECK(near(fly.pose().position, glm::vec3(0.0f))); // turning does not move
}

TEST_CASE("fly camera: the wheel changes the speed by 25 % a step") {
    FlyCamera fly;
    fly.set_speed(8.0f);
    CameraInput wheel;
    wheel.zoom = 2.0f;
    fly.update(wheel);
    CHECK(fly.speed() == doctest::Approx(12.5f));
}

TEST_CASE("orbit camera: turning keeps the target and the distance, zoom shortens it") {
    OrbitCamera orbit;
    orbit.start_from(scene_camera());
    CHECK(same_view(orbit.pose(), scene_camera()));
    const float distance = glm::length(scene_camera().position);
    CHECK(orbit.distance() == doctest::Approx(distance));

    CameraInput drag;
    drag.look = {300.0f, 120.0f};
    orbit.update(drag);
    const CameraPose turned = orbit.pose();
    CHECK(near(turned.look_at, glm::vec3(0.0f)));
    CHECK(glm::length(turned.position - turned.look_at) == doctest::Approx(distance));
    CHECK_FALSE(near(turned.position, scene_camera().position, 0.5f));

    CameraInput wheel;
    wheel.zoom = 1.0f;
    orbit.update(wheel);
    CHECK(orbit.distance() == doctest::Approx(distance * 0.85f));
    CHECK(near(orbit.pose().look_at, glm::vec3(0.0f)));
}

TEST_CASE("camera rig: switching fly <-> orbit never jumps, scene mode shows the scene camera") {
    CameraRig rig(scene_camera());
    CHECK(rig.mode() == CameraMode::Scene);
    CHECK(same_view(rig.pose(), scene_camera()));

    rig.set_mode(CameraMode::Fly);
    CHECK(same_view(rig.pose(), scene_camera()));
    CameraInput input;
    input.move = {0.3f, 0.2f, 1.0f};
    input.look = {40.0f, -25.0f};
    input.dt = 0.25f;
    rig.update(input);
    const CameraPose flown = rig.pose();
    CHECK_FALSE(same_view(flown, scene_camera()));

    rig.set_mode(CameraMode::Orbit);
    CHECK(same_view(rig.pose(), flown));
    input.look = {-70.0f, 10.0f};
    rig.update(input);
    const CameraPose orbited = rig.pose();

    rig.set_mode(CameraMode::Fly);
    CHECK(same_view(rig.pose(), orbited));

    rig.set_fov(35.0f);
    CHECK(rig.pose().fov_degrees == 35.0f);
    rig.set_mode(CameraMode::Scene);
    CHECK(rig.pose().position == scene_camera().position);
    CHECK(rig.pose().fov_degrees == 35.0f); // the rig's lens, changed by the menu
    CHECK_THROWS_AS(rig.set_fov(180.0f), orrery::PreconditionError);

    // In the scene mode input does nothing.
    rig.update(input);
    CHECK(rig.pose().position == scene_camera().position);
    input.dt = -1.0f;
    CHECK_THROWS_AS(rig.update(input), orrery::PreconditionError);
}
