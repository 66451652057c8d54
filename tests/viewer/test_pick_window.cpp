// Picking in the window: a synthetic left click (the pointer warped through GLFW, the button
// press and release sent to the window as X events, which GLFW reads as it reads real ones) on the
// red sphere selects it, tints it and names it in the menu state; a click on the background and
// Esc clear the selection. Under an X server of the test's own (xvfb).

#include <orrery/viewer/viewer.hpp>

#include <doctest/doctest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <X11/Xlib.h>
#include <X11/keysym.h>

// GLFW's native X11 access (glfw3native.h, whose X11 part also wants the Xrandr headers, which
// nothing else here needs): the two functions, as Debian's libglfw3 exports them.
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
}

#include <cmath>
#include <cstdlib>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include <orrery/testing/xvfb.hpp>

using namespace orrery;
using render::Image;

namespace {

bool display_ready() {
    return testing::in_process_display_ready();
}

// Where a world point of the window scene (tests/data/window_test.xml: eye (0, 0, 5) looking at
// the origin, fov 60, near 1, far 100) lands in its 640 x 480 window.
glm::ivec2 project(glm::vec3 p) {
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    const glm::mat4 projection =
        glm::perspective(glm::radians(60.0f), 640.0f / 480.0f, 1.0f, 100.0f);
    const glm::vec4 clip = projection * view * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<int>(std::floor((ndc.x * 0.5f + 0.5f) * 640.0f)),
            static_cast<int>(std::floor((0.5f - ndc.y * 0.5f) * 480.0f))};
}

void send_button(GLFWwindow* window, int type, glm::ivec2 at) {
    Display* display = glfwGetX11Display();
    XEvent event{};
    event.xbutton.type = type;
    event.xbutton.display = display;
    event.xbutton.window = glfwGetX11Window(window);
    event.xbutton.root = DefaultRootWindow(display);
    event.xbutton.x = at.x;
    event.xbutton.y = at.y;
    event.xbutton.button = Button1;
    event.xbutton.same_screen = True;
    event.xbutton.time = CurrentTime;
    XSendEvent(display, event.xbutton.window, True,
               type == ButtonPress ? ButtonPressMask : ButtonReleaseMask, &event);
    XSync(display, False); // the event is in the queue GLFW reads before the next step
}

void send_key(GLFWwindow* window, KeySym key) {
    Display* display = glfwGetX11Display();
    for (const int type : {KeyPress, KeyRelease}) {
        XEvent event{};
        event.xkey.type = type;
        event.xkey.display = display;
        event.xkey.window = glfwGetX11Window(window);
        event.xkey.root = DefaultRootWindow(display);
        event.xkey.keycode = XKeysymToKeycode(display, key);
        event.xkey.same_screen = True;
        event.xkey.time = CurrentTime;
        XSendEvent(display, event.xkey.window, True,
                   type == KeyPress ? KeyPressMask : KeyReleaseMask, &event);
    }
    XSync(display, False); // the event is in the queue GLFW reads before the next step
}

// A left click at window pixel `at`, then frames until the viewer has the answer (it reads the
// pixel back a frame or so later).
void click(viewer::Viewer& v, glm::ivec2 at) {
    GLFWwindow* window = v.window().handle();
    glfwSetCursorPos(window, at.x, at.y);
    auto step = [&] {
        auto more = v.step();
        REQUIRE_MESSAGE(more.ok(), more.error().describe());
    };
    step(); // the pointer's move arrives before the press
    send_button(window, ButtonPress, at);
    step();
    send_button(window, ButtonRelease, at);
    for (int i = 0; i < 6; ++i) {
        step();
    }
}

} // namespace

TEST_CASE("a click on an object selects it, tints it and a background click clears it") {
    if (!display_ready()) {
        return;
    }
    auto opened = viewer::Viewer::open(ORRERY_WINDOW_SCENE,
                                       {.paused = true, .menu = false, .post = std::nullopt});
    REQUIRE_MESSAGE(opened.ok(), opened.error().describe());
    viewer::Viewer v = std::move(opened).value();
    for (int i = 0; i < 2; ++i) {
        REQUIRE(v.step().ok());
    }
    CHECK_FALSE(v.menu().selection.has_value());

    // The red sphere (group 1, <model> on line 21 of the window scene) at world (2, 0, 0).
    const glm::ivec2 red = project({2, 0, 0});
    click(v, red);
    REQUIRE(v.menu().selection.has_value());
    const stage::PickHit hit = *v.menu().selection;
    CHECK(hit.node == 1);
    CHECK(hit.draw == 0);
    CHECK(hit.line == 21);
    // The point clicked lies on the unit sphere around (2, 0, 0), on the side facing the eye.
    CHECK(glm::length(hit.world - glm::vec3(2, 0, 0)) == doctest::Approx(1.0).epsilon(0.02));
    CHECK(hit.world.z > 0.5f);

    // Selected: the emissive red is tinted towards orange (green rises from 0).
    Image shot;
    REQUIRE(v.step(&shot).ok());
    const auto p = shot.at(red.x, red.y);
    CHECK(p.r >= 250);
    CHECK(p.g > 60);

    // The white sphere at (-2, 0, 0) is group 2.
    click(v, project({-2, 0, 0}));
    REQUIRE(v.menu().selection.has_value());
    CHECK(v.menu().selection->node == 2);

    // The background clears it.
    click(v, {630, 470});
    CHECK_FALSE(v.menu().selection.has_value());
    REQUIRE(v.step(&shot).ok());
    CHECK(shot.at(red.x, red.y).g <= 5); // untinted again

    // Esc clears a selection first; with nothing selected it closes the window.
    click(v, red);
    REQUIRE(v.menu().selection.has_value());
    send_key(v.window().handle(), XK_Escape);
    auto more = v.step();
    REQUIRE(more.ok());
    CHECK(*more);
    CHECK_FALSE(v.menu().selection.has_value());
    send_key(v.window().handle(), XK_Escape);
    more = v.step();
    REQUIRE(more.ok());
    if (*more) { // the close request is seen at the next step
        more = v.step();
        REQUIRE(more.ok());
    }
    CHECK_FALSE(*more);
}

TEST_CASE("a drag turns the camera and selects nothing") {
    if (!display_ready()) {
        return;
    }
    auto opened = viewer::Viewer::open(ORRERY_WINDOW_SCENE,
                                       {.paused = true, .menu = false, .post = std::nullopt});
    REQUIRE_MESSAGE(opened.ok(), opened.error().describe());
    viewer::Viewer v = std::move(opened).value();
    REQUIRE(v.step().ok());
    GLFWwindow* window = v.window().handle();
    const glm::ivec2 red = project({2, 0, 0});
    glfwSetCursorPos(window, red.x, red.y);
    REQUIRE(v.step().ok());
    send_button(window, ButtonPress, red);
    REQUIRE(v.step().ok());
    glfwSetCursorPos(window, red.x - 40, red.y);
    REQUIRE(v.step().ok());
    send_button(window, ButtonRelease, {red.x - 40, red.y});
    for (int i = 0; i < 5; ++i) {
        REQUIRE(v.step().ok());
    }
    CHECK_FALSE(v.menu().selection.has_value());
}
