#include <orrery/viewer/viewer.hpp>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <orrery/render/framebuffer.hpp>
#include <orrery/render/headless_context.hpp>
#include <orrery/stage/image_file.hpp>
#include <orrery/stage/stage.hpp>
#include <orrery/viewer/reloadable.hpp>

namespace orrery::viewer {

namespace {

// The window's stage times its passes for the menu, one frame in eight: the menu's figures
// refresh a few times a second, and the other frames skip the timer queries (which cost llvmpipe
// about 3 % of the demo's frame: 27.7 against 28.5 frames/s in a window under Xvfb).
const stage::StageOptions menu_stage_options{.pass_timing = true, .pass_timing_every = 8};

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
    // A left click (press and release without dragging the camera) in window coordinates.
    std::optional<glm::dvec2> click;
    // Where the left button went down; empty while it is up or when ImGui took the press.
    std::optional<glm::dvec2> press;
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

// A click selects (picking): the left button pressed and released within a few pixels, on the
// picture rather than the menu. Anything longer is a camera drag.
void on_mouse_button(GLFWwindow* window, int button, int action, int /*mods*/) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) {
        return;
    }
    Events& e = events_of(window);
    glm::dvec2 at(0.0);
    glfwGetCursorPos(window, &at.x, &at.y);
    if (action == GLFW_PRESS) {
        const bool menu = ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse;
        e.press = menu ? std::nullopt : std::optional(at);
        return;
    }
    if (action == GLFW_RELEASE && e.press) {
        constexpr double max_click_travel = 3.0; // pixels
        if (glm::length(at - *e.press) <= max_click_travel) {
            e.click = at;
        }
        e.press.reset();
    }
}

void on_scroll(GLFWwindow* window, double /*x*/, double y) {
    if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse) {
        return;
    }
    events_of(window).scroll += static_cast<float>(y);
}

// Continuous input (held keys, mouse motion) for the camera.
stage::CameraInput poll_camera_input(GLFWwindow* window, glm::dvec2& last_cursor, float dt,
                                     float scroll) {
    stage::CameraInput input;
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
    return fmt::format("orrery-{}.png", stamp);
}

class DearImGui {
public:
    explicit DearImGui(GLFWwindow* window) {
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
std::string postfx_problem(const MenuPost& post) {
    if (post.enabled) {
        if (auto ok = postfx::validate(post.settings); !ok) {
            return ok.error().describe();
        }
    }
    return {};
}

} // namespace

struct Viewer::Impl {
    ViewerOptions options;
    std::filesystem::path scene_path;
    Reloadable<stage::LoadedScene> loaded;
    GlWindow window;
    std::unique_ptr<Events> events = std::make_unique<Events>();
    std::unique_ptr<DearImGui> imgui;
    std::string gl_info;
    std::unique_ptr<stage::Stage> stage; // rebuilt on reload
    MenuState menu;
    stage::CameraRig rig;
    glm::dvec2 cursor{0.0};
    double last = 0.0;
    float smoothed_ms = 16.7f;
    int frames_done = 0;

    Impl(ViewerOptions o, std::filesystem::path path, Reloadable<stage::LoadedScene> l, GlWindow w)
        : options(std::move(o)), scene_path(std::move(path)), loaded(std::move(l)),
          window(std::move(w)), rig(loaded.value().scene.camera) {}

    void reload();
    void take_screenshot(const std::filesystem::path& path);
};

Viewer::Viewer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Viewer::Viewer(Viewer&&) noexcept = default;
Viewer& Viewer::operator=(Viewer&&) noexcept = default;
Viewer::~Viewer() {
    if (impl_) {
        // GL objects go before the context and ImGui, and ImGui before GLFW.
        impl_->stage.reset();
        impl_->imgui.reset();
    }
}

GlWindow& Viewer::window() noexcept {
    return impl_->window;
}
MenuState& Viewer::menu() noexcept {
    return impl_->menu;
}
stage::CameraRig& Viewer::cameras() noexcept {
    return impl_->rig;
}

Result<Viewer> Viewer::open(const std::filesystem::path& scene_path, const ViewerOptions& options) {
    if (auto missing = missing_display()) {
        return Error{"", 0,
                     fmt::format("cannot open a window: {}; render to a file instead with "
                                 "--headless -o OUT.png",
                                 *missing)};
    }
    if (options.post) {
        if (Status valid = postfx::validate(*options.post); !valid) {
            return valid.error();
        }
    }
    // The scene's loader: stage::load_scene, its warnings handed to the caller at every load.
    const auto load = [warned = options.on_warnings](const std::filesystem::path& path) {
        std::vector<Error> warnings;
        Result<stage::LoadedScene> loaded = stage::load_scene_with_warnings(path, warnings);
        if (warned && !warnings.empty()) {
            warned(warnings);
        }
        return loaded;
    };
    auto opened = Reloadable<stage::LoadedScene>::open(scene_path, load);
    if (!opened) {
        return opened.error();
    }
    const scene::Scene& first = opened->value().scene;
    auto window = GlWindow::open(first.window.width, first.window.height,
                                 "Orrery - " + scene_path.filename().string(), options.vsync);
    if (!window) {
        return Error{"", 0,
                     window.error().describe() +
                         "; render to a file instead with --headless -o OUT.png"};
    }
    auto impl = std::make_unique<Impl>(options, scene_path, std::move(*opened), std::move(*window));
    GLFWwindow* handle = impl->window.handle();
    glfwSetWindowUserPointer(handle, impl->events.get());
    // Ours first: ImGui's backend chains to callbacks installed before it.
    glfwSetKeyCallback(handle, on_key);
    glfwSetScrollCallback(handle, on_scroll);
    glfwSetMouseButtonCallback(handle, on_mouse_button);
    impl->imgui = std::make_unique<DearImGui>(handle);
    impl->gl_info = impl->window.renderer_string();

    const glm::ivec2 size = glm::max(impl->window.framebuffer_size(), glm::ivec2(1));
    auto created = stage::Stage::create(impl->loaded.value(), size.x, size.y, menu_stage_options);
    if (!created) {
        return created.error();
    }
    impl->stage = std::make_unique<stage::Stage>(std::move(*created));

    const scene::Scene& loaded = impl->loaded.value().scene; // `first` moved into impl
    MenuState& menu = impl->menu;
    menu.visible = options.menu;
    menu.paused = options.paused;
    menu.time = options.start_time;
    menu.children = node_children(loaded);
    menu.view = stage::default_view(loaded);
    menu.view.look = options.look;
    menu.post.enabled = options.post.has_value();
    menu.post.settings = options.post.value_or(postfx::Settings{});
    double x = 0.0;
    double y = 0.0;
    glfwGetCursorPos(handle, &x, &y);
    impl->cursor = {x, y};
    impl->last = glfwGetTime();
    return Viewer(std::move(impl));
}

void Viewer::Impl::reload() {
    // The new scene must load and upload before it replaces the old one: until then the old
    // scene and its stage stay as they are. Camera and time stay as they are too.
    std::unique_ptr<stage::Stage> next;
    const bool replaced = loaded.reload([&](const stage::LoadedScene& candidate) -> Status {
        auto created =
            stage::Stage::create(candidate, stage->width(), stage->height(), menu_stage_options);
        if (!created) {
            return created.error();
        }
        next = std::make_unique<stage::Stage>(std::move(*created));
        return Ok{};
    });
    if (!replaced) {
        const Error& e = *loaded.error();
        menu.message = "reload failed: " + e.describe();
        // The compiler-style line every Orrery program prints for bad input, plus what happened.
        std::fprintf(stderr, "%s: error: %s (reload failed: the last good scene stays)\n",
                     e.file.empty() ? "engine" : e.where().c_str(), e.message.c_str());
        return;
    }
    stage = std::move(next);
    menu.selection.reset(); // the draw it named belongs to the old scene
    rig.set_scene_camera(loaded.value().scene.camera);
    menu.children = node_children(loaded.value().scene);
    menu.message = "reloaded " + scene_path.string();
}

Result<bool> Viewer::step(render::Image* capture) {
    Impl& v = *impl_;
    MenuState& menu = v.menu;
    if (v.window.should_close()) {
        return false;
    }
    glfwPollEvents();
    const double now = glfwGetTime();
    const float wall_dt = static_cast<float>(now - v.last);
    v.last = now;
    v.smoothed_ms += (wall_dt * 1000.0f - v.smoothed_ms) * 0.05f;

    // One-shot keys and menu buttons.
    Events& events = *v.events;
    // The answer to a click of an earlier frame, once the GL has it.
    if (auto answer = v.stage->poll_pick()) {
        menu.selection = answer->hit;
        menu.reveal_selection = answer->hit.has_value();
    }
    if (events.quit) {
        // Esc clears the selection first, and closes the window when nothing is selected.
        if (menu.selection) {
            menu.selection.reset();
        } else {
            v.window.request_close();
        }
    }
    if (menu.clear_selection_requested) {
        menu.selection.reset();
        menu.clear_selection_requested = false;
    }
    if (events.toggle_menu) {
        menu.visible = !menu.visible;
    }
    if (events.toggle_pause) {
        menu.paused = !menu.paused;
    }
    if (events.camera_mode >= 0) {
        v.rig.set_mode(static_cast<stage::CameraMode>(events.camera_mode));
    }
    if (menu.reset_camera_requested) {
        v.rig.set_mode(stage::CameraMode::Scene);
        v.rig.set_fov(v.loaded.value().scene.camera.fov_degrees);
    }
    if (events.reload || menu.reload_requested) {
        v.reload();
    }
    const bool want_screenshot = events.screenshot || menu.screenshot_requested;
    const float scroll = events.scroll;
    const std::optional<glm::dvec2> click = events.click;
    const std::optional<glm::dvec2> press = events.press;
    events = Events{};
    events.press = press; // a press still held goes on to the next frame
    menu.reload_requested = false;
    menu.screenshot_requested = false;
    menu.reset_camera_requested = false;

    // Time: real time in normal use; exactly 1/60 s a frame when a frame count is set.
    const float dt = v.options.frames > 0 ? 1.0f / 60.0f : wall_dt;
    v.rig.update(poll_camera_input(v.window.handle(), v.cursor, wall_dt, scroll));

    const glm::ivec2 size = v.window.framebuffer_size();
    if (size.x <= 0 || size.y <= 0) {
        glfwWaitEvents(); // minimised: nothing to draw
        return !v.window.should_close();
    }
    if (Status resized = v.stage->resize(size.x, size.y); !resized) {
        return resized.error();
    }
    if (std::string problem = postfx_problem(menu.post); !problem.empty()) {
        menu.message = problem; // a menu value out of range: show the plain picture meanwhile
        menu.post.enabled = false;
    }
    render::ViewOptions view = menu.view;
    view.highlight = menu.selection ? static_cast<int>(menu.selection->draw) : -1;
    const stage::FrameRequest request{.time = menu.time,
                                      .camera = v.rig.pose(),
                                      .view = view,
                                      .switches = menu.switches,
                                      .post = menu.post.active()};
    if (Status drawn = v.stage->draw(request, 0); !drawn) {
        return drawn.error();
    }
    if (click) {
        // Window coordinates to framebuffer pixels (they differ on high-DPI screens).
        int window_w = 0;
        int window_h = 0;
        glfwGetWindowSize(v.window.handle(), &window_w, &window_h);
        const glm::dvec2 scale =
            glm::dvec2(size) / glm::dvec2(glm::max(glm::ivec2(window_w, window_h), 1));
        const glm::ivec2 pixel(glm::floor(*click * scale));
        if (pixel.x >= 0 && pixel.y >= 0 && pixel.x < size.x && pixel.y < size.y) {
            v.stage->request_pick(pixel.x, pixel.y); // read back a frame later, no stall
        }
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const MenuContext context{.scene = v.stage->scene(),
                              .frame = v.stage->frame(),
                              .stats = v.stage->stats(),
                              .passes = v.stage->pass_timer().latest(),
                              .passes_every = menu_stage_options.pass_timing_every,
                              .frame_ms = v.smoothed_ms,
                              .fps = v.smoothed_ms > 0.0f ? 1000.0f / v.smoothed_ms : 0.0f,
                              .reload_error = v.loaded.error(),
                              .gl_info = v.gl_info};
    draw_menu(menu, v.rig, context);
    ImGui::Render();
    render::bind_default_framebuffer(size.x, size.y);
    v.stage->pass_timer().begin(render::Pass::Menu);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    v.stage->pass_timer().end(render::Pass::Menu);

    ++v.frames_done;
    const bool last_frame = v.options.frames > 0 && v.frames_done >= v.options.frames;
    const bool final_shot = last_frame && !v.options.screenshot.empty();
    if (capture != nullptr || want_screenshot || final_shot) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        render::Image shot = render::read_framebuffer(0, 0, size.x, size.y);
        if (want_screenshot || final_shot) {
            const std::filesystem::path path =
                final_shot ? v.options.screenshot
                           : std::filesystem::path(default_screenshot_name());
            if (Status written = stage::write_png(shot, path); !written) {
                if (final_shot) {
                    return written.error();
                }
                menu.message = "screenshot failed: " + written.error().describe();
                std::fprintf(stderr, "%s\n", menu.message.c_str());
            } else {
                menu.message = "screenshot written to " +
                               std::filesystem::absolute(path).lexically_normal().string();
                std::printf("%s\n", menu.message.c_str());
                std::fflush(stdout);
            }
        }
        if (capture != nullptr) {
            *capture = std::move(shot);
        }
    }
    v.window.swap_buffers();
    if (!menu.paused) {
        menu.time += static_cast<double>(dt * menu.speed);
    }
    return !last_frame && !v.window.should_close();
}

Status Viewer::run() {
    for (;;) {
        Result<bool> more = step();
        if (!more) {
            return more.error();
        }
        if (!*more) {
            return Ok{};
        }
    }
}

} // namespace orrery::viewer
