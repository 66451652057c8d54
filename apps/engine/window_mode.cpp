#include "window_mode.hpp"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include <orrery/render/framebuffer.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/render/image.hpp>

#include "camera.hpp"
#include "debug_menu.hpp"
#include "gl_window.hpp"
#include "reloadable.hpp"
#include "scene_bridge.hpp"

namespace orrery::engine {

namespace {

constexpr int exit_bad_input = 2;

int fail(const std::string& message) {
    std::fprintf(stderr, "engine: error: %s\n", message.c_str());
    return exit_bad_input;
}

CameraPose pose_of(const scene::Camera& c) {
    CameraPose p;
    p.eye = c.position;
    p.target = c.look_at;
    p.up = c.up;
    p.fov_degrees = c.fov_degrees;
    p.near_plane = c.z_near;
    p.far_plane = c.z_far;
    return p;
}

// Keys that act once per press, collected by the GLFW key callback (which ImGui's backend chains
// to), and the wheel.
struct Events {
    bool quit = false;
    bool toggle_menu = false;
    bool reload = false;
    bool screenshot = false;
    bool toggle_pause = false;
    int camera_mode = -1;
    float scroll = 0.0f;
};

Events& events_of(GLFWwindow* window) {
    return *static_cast<Events*>(glfwGetWindowUserPointer(window));
}

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
    if (action != GLFW_PRESS) {
        return;
    }
    Events& e = events_of(window);
    // Function keys work even while ImGui has the keyboard; letters only when it does not.
    const bool typing = ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantTextInput;
    switch (key) {
    case GLFW_KEY_ESCAPE:
        e.quit = true;
        break;
    case GLFW_KEY_F1:
        e.toggle_menu = true;
        break;
    case GLFW_KEY_F5:
        e.reload = true;
        break;
    case GLFW_KEY_F12:
        e.screenshot = true;
        break;
    case GLFW_KEY_P:
        e.toggle_pause = !typing;
        break;
    case GLFW_KEY_1:
    case GLFW_KEY_2:
    case GLFW_KEY_3:
        if (!typing) {
            e.camera_mode = key - GLFW_KEY_1;
        }
        break;
    default:
        break;
    }
}

void on_scroll(GLFWwindow* window, double /*x*/, double y) {
    if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse) {
        return;
    }
    events_of(window).scroll += static_cast<float>(y);
}

// Continuous input (held keys, mouse motion) for the camera.
CameraInput poll_camera_input(GLFWwindow* window, glm::dvec2& last_cursor, float dt, float scroll) {
    CameraInput input;
    input.dt = dt;
    input.zoom = scroll;
    const ImGuiIO& io = ImGui::GetIO();
    double x = 0.0;
    double y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    const glm::dvec2 cursor(x, y);
    const glm::dvec2 delta = cursor - last_cursor;
    last_cursor = cursor;
    const bool dragging =
        !io.WantCaptureMouse && (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS ||
                                 glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS);
    if (dragging) {
        input.look = glm::vec2(delta);
    }
    if (!io.WantCaptureKeyboard) {
        auto held = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS ? 1.0f : 0.0f; };
        input.move = {held(GLFW_KEY_D) - held(GLFW_KEY_A), held(GLFW_KEY_E) - held(GLFW_KEY_Q),
                      held(GLFW_KEY_W) - held(GLFW_KEY_S)};
        input.fast = held(GLFW_KEY_LEFT_SHIFT) + held(GLFW_KEY_RIGHT_SHIFT) > 0.0f;
    }
    return input;
}

std::string default_screenshot_name() {
    const std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    return std::string("orrery-") + stamp + ".png";
}

// Everything that depends on the loaded scene and is rebuilt on reload.
struct Live {
    GpuScene gpu;
    int generation = -1;
};

class DearImGui {
public:
    DearImGui(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // no imgui.ini left in the working folder
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 450 core");
    }
    ~DearImGui() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    DearImGui(const DearImGui&) = delete;
    DearImGui& operator=(const DearImGui&) = delete;
};

// Why the menu's post-processing settings cannot be used, or "" when they can.
std::string postfx_valid(const MenuPost& post) {
#if ORRERY_ENGINE_POSTFX
    if (post.enabled) {
        if (auto ok = postfx::validate(post.settings); !ok) {
            return ok.error().describe();
        }
    }
#else
    (void)post;
#endif
    return {};
}

} // namespace

void add_window_options(CLI::App& app, WindowOptions& options) {
    app.add_flag("--pause", options.pause, "Window: start with the time stopped (P toggles)");
    app.add_flag("--no-vsync", options.no_vsync, "Window: do not wait for the display's refresh");
    app.add_flag("--no-menu", options.no_menu, "Window: start with the menu hidden (F1 shows it)");
    app.add_flag("--no-postfx", options.no_postfx,
                 "Window: start with the plain sRGB output instead of the HDR post-processing "
                 "(bloom, tone mapping; the menu switches it)");
    // For tests: a fixed number of frames, then exit.
    app.add_option("--frames", options.frames,
                   "Window: render N frames (time advancing 1/60 s each unless --pause), "
                   "then exit")
        ->check(CLI::Range(1, 1000000))
        ->group("");
    app.add_flag("--menu-expanded", options.menu_expanded,
                 "Window: open every section of the menu and the scene tree's first levels")
        ->group("");
    app.add_option_function<std::string>(
           "--resize",
           [&options](const std::string& text) {
               const auto x = text.find('x');
               try {
                   options.resize_width = std::stoi(text.substr(0, x));
                   options.resize_height = std::stoi(text.substr(x + 1));
               } catch (const std::exception&) {
                   throw CLI::ValidationError("--resize", "expected WxH, got '" + text + "'");
               }
               if (x == std::string::npos || options.resize_width < 1 ||
                   options.resize_height < 1) {
                   throw CLI::ValidationError("--resize", "expected WxH, got '" + text + "'");
               }
           },
           "Window: resize to WxH after the first frame")
        ->group("");
    app.add_option("--screenshot", options.screenshot,
                   "Window: write the last frame to this PNG before exiting (with --frames)")
        ->group("");
}

int run_window(const std::filesystem::path& scene_path, std::optional<double> start_time,
               const WindowOptions& options, const PostProcessing* post) {
    if (auto missing = missing_display()) {
        return fail("cannot open a window: " + *missing +
                    "; render to a file instead with --headless -o OUT.png");
    }
    auto opened = Reloadable<LoadedScene>::open(scene_path, load_scene_and_models);
    if (!opened) {
        return fail(opened.error().describe());
    }
    Reloadable<LoadedScene>& loaded = *opened;
    const scene::Scene& first = loaded.value().scene;

    const std::string title = "Orrery - " + scene_path.filename().string();
    auto window = GlWindow::open(first.window.width, first.window.height, title, !options.no_vsync);
    if (!window) {
        return fail(window.error().describe() +
                    "; render to a file instead with --headless -o OUT.png");
    }
    Events events;
    glfwSetWindowUserPointer(window->handle(), &events);
    // Ours first: ImGui's backend chains to callbacks installed before it.
    glfwSetKeyCallback(window->handle(), on_key);
    glfwSetScrollCallback(window->handle(), on_scroll);
    const DearImGui imgui(window->handle());
    const std::string gl_info = window->renderer_string();

    auto gpu = upload_scene(loaded.value());
    if (!gpu) {
        return fail(gpu.error().describe());
    }
    Live live{std::move(*gpu), loaded.generation()};
    const glm::ivec2 first_size = glm::max(window->framebuffer_size(), glm::ivec2(1));
    auto presenter = Presenter::create(first_size.x, first_size.y);
    if (!presenter) {
        return fail(presenter.error().describe());
    }

    MenuState menu;
    menu.visible = !options.no_menu;
    menu.expand_all = options.menu_expanded;
    menu.paused = options.pause;
    menu.time = start_time.value_or(0.0);
    menu.children = node_children(first);
    menu.view = default_view(first);
    menu.post.enabled = menu.post.enabled && !options.no_postfx;
    if (post != nullptr) {
        menu.post.settings = *post;
    }
    CameraRig rig(pose_of(first.camera));

    scene::Frame frame;
    render::FrameInput input;
    glm::dvec2 cursor(0.0);
    {
        double x = 0.0;
        double y = 0.0;
        glfwGetCursorPos(window->handle(), &x, &y);
        cursor = {x, y};
    }
    double last = glfwGetTime();
    float smoothed_ms = 16.7f;
    int frames_done = 0;

    while (!window->should_close()) {
        glfwPollEvents();
        const double now = glfwGetTime();
        const float wall_dt = static_cast<float>(now - last);
        last = now;
        smoothed_ms += (wall_dt * 1000.0f - smoothed_ms) * 0.05f;

        // One-shot keys and menu buttons.
        if (events.quit) {
            window->request_close();
        }
        if (events.toggle_menu) {
            menu.visible = !menu.visible;
        }
        if (events.toggle_pause) {
            menu.paused = !menu.paused;
        }
        if (events.camera_mode >= 0) {
            rig.set_mode(static_cast<CameraMode>(events.camera_mode));
        }
        if (menu.reset_camera_requested) {
            rig.set_mode(CameraMode::scene);
            rig.set_fov(loaded.value().scene.camera.fov_degrees);
        }
        if (events.reload || menu.reload_requested) {
            if (loaded.reload()) {
                // New GPU resources for the new scene; camera and time stay as they are.
                auto next = upload_scene(loaded.value());
                if (next) {
                    live = Live{std::move(*next), loaded.generation()};
                    rig.set_scene_camera(pose_of(loaded.value().scene.camera));
                    menu.children = node_children(loaded.value().scene);
                    menu.message = "reloaded " + scene_path.string();
                } else {
                    menu.message = "reload failed: " + next.error().describe();
                }
            } else {
                menu.message.clear();
                std::fprintf(stderr, "engine: reload failed, keeping the last good scene: %s\n",
                             loaded.error()->describe().c_str());
            }
        }
        const bool want_screenshot = events.screenshot || menu.screenshot_requested;
        const float scroll = events.scroll;
        events = Events{};
        menu.reload_requested = false;
        menu.screenshot_requested = false;
        menu.reset_camera_requested = false;

        // Time: real time in normal use; exactly 1/60 s a frame in the fixed-frame test mode.
        const float dt = options.frames > 0 ? 1.0f / 60.0f : wall_dt;
        rig.update(poll_camera_input(window->handle(), cursor, wall_dt, scroll));

        const glm::ivec2 size = window->framebuffer_size();
        if (size.x <= 0 || size.y <= 0) {
            glfwWaitEvents(); // minimised: nothing to draw
            continue;
        }
        if (auto resized = presenter->resize(size.x, size.y); !resized) {
            return fail(resized.error().describe());
        }

        const LoadedScene& current = loaded.value();
        scene::evaluate_into(current.scene, menu.time, frame);
        const CameraPose pose = rig.pose();
        const render::Camera camera{
            view_matrix(pose),
            projection_matrix(pose, static_cast<float>(size.x) / static_cast<float>(size.y))};
        build_frame_input(frame, live.gpu, camera, menu.switches, input);
        if (auto drawn = live.gpu.renderer.render(input, menu.view, presenter->hdr_target());
            !drawn) {
            return fail(drawn.error().describe());
        }
        if (auto valid = postfx_valid(menu.post); !valid.empty()) {
            menu.message = valid; // a menu value out of range: show the plain picture meanwhile
            menu.post.enabled = false;
        }
        if (auto shown = presenter->present(menu.post.active(), 0); !shown) {
            return fail(shown.error().describe());
        }

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        const MenuContext context{current,
                                  frame,
                                  live.gpu.renderer.stats(),
                                  smoothed_ms,
                                  smoothed_ms > 0.0f ? 1000.0f / smoothed_ms : 0.0f,
                                  loaded.error(),
                                  gl_info};
        draw_menu(menu, rig, context);
        ImGui::Render();
        render::bind_default_framebuffer(size.x, size.y);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        ++frames_done;
        const bool last_frame = options.frames > 0 && frames_done >= options.frames;
        if (want_screenshot || (last_frame && !options.screenshot.empty())) {
            glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
            glReadBuffer(GL_BACK);
            const render::Image shot = render::read_framebuffer(0, 0, size.x, size.y);
            const std::filesystem::path path =
                last_frame && !options.screenshot.empty()
                    ? options.screenshot
                    : std::filesystem::path(default_screenshot_name());
            if (auto written = render::write_png(shot, path); !written) {
                menu.message = "screenshot failed: " + written.error().describe();
                std::fprintf(stderr, "engine: %s\n", menu.message.c_str());
                if (last_frame) {
                    return exit_bad_input;
                }
            } else {
                menu.message = "screenshot written to " +
                               std::filesystem::absolute(path).lexically_normal().string();
                std::printf("engine: %s\n", menu.message.c_str());
                std::fflush(stdout);
            }
        }
        window->swap_buffers();
        if (last_frame) {
            break;
        }
        if (frames_done == 1 && options.resize_width > 0) {
            glfwSetWindowSize(window->handle(), options.resize_width, options.resize_height);
        }
        if (!menu.paused) {
            menu.time += static_cast<double>(dt * menu.speed);
        }
    }
    return 0;
}

} // namespace orrery::engine
