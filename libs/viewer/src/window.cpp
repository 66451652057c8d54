#include <orrery/viewer/window.hpp>

#include <glad/gl.h>
// glad first: GLFW must not pull in the system's GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include <orrery/render/debug_output.hpp>

namespace orrery::viewer {

namespace {

// GLFW reports errors through a callback; the last one explains a failed call.
std::string& last_glfw_error() {
    static std::string message;
    return message;
}

void on_glfw_error(int code, const char* description) {
    last_glfw_error() = fmt::format("{} (GLFW error {})",
                                    description != nullptr ? description : "unknown error", code);
}

const char* gl_string(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s != nullptr ? s : "";
}

} // namespace

std::optional<std::string> missing_display() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((x11 == nullptr || *x11 == '\0') && (wayland == nullptr || *wayland == '\0')) {
        return std::string("no display (DISPLAY and WAYLAND_DISPLAY are unset)");
    }
    return std::nullopt;
}

struct GlWindow::Impl {
    GLFWwindow* window = nullptr;
    ~Impl() {
        if (window != nullptr) {
            glfwDestroyWindow(window);
        }
        glfwTerminate();
    }
};

GlWindow::GlWindow(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlWindow::GlWindow(GlWindow&&) noexcept = default;
GlWindow& GlWindow::operator=(GlWindow&&) noexcept = default;
GlWindow::~GlWindow() = default;

Result<GlWindow> GlWindow::open(int width, int height, const std::string& title, bool vsync) {
    glfwSetErrorCallback(on_glfw_error);
    last_glfw_error().clear();
    if (glfwInit() != GLFW_TRUE) {
        return Error{"", 0, "cannot open a window: " + last_glfw_error()};
    }
    auto impl = std::make_unique<Impl>(); // from here on its destructor calls glfwTerminate()
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE); // the resolve pass encodes sRGB itself
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, render::gl_debug_default() ? GLFW_TRUE : GLFW_FALSE);
    impl->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (impl->window == nullptr) {
        return Error{"", 0,
                     fmt::format("cannot open a {}x{} window with an OpenGL 4.5 core context: {}",
                                 width, height, last_glfw_error())};
    }
    glfwMakeContextCurrent(impl->window);
    if (gladLoadGL(glfwGetProcAddress) == 0) {
        return Error{"", 0, "cannot load the OpenGL 4.5 functions for the window's context"};
    }
    if (render::gl_debug_default()) {
        render::enable_gl_debug_output();
    }
    glfwSwapInterval(vsync ? 1 : 0);
    return GlWindow(std::move(impl));
}

GLFWwindow* GlWindow::handle() const noexcept {
    return impl_->window;
}

glm::ivec2 GlWindow::framebuffer_size() const {
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(impl_->window, &w, &h);
    return {w, h};
}

bool GlWindow::should_close() const {
    return glfwWindowShouldClose(impl_->window) == GLFW_TRUE;
}

void GlWindow::request_close() {
    glfwSetWindowShouldClose(impl_->window, GLFW_TRUE);
}

void GlWindow::swap_buffers() {
    glfwSwapBuffers(impl_->window);
}

void GlWindow::set_size(int width, int height) {
    glfwSetWindowSize(impl_->window, width, height);
}

std::string GlWindow::renderer_string() const {
    return fmt::format("{}, OpenGL {}", gl_string(GL_RENDERER), gl_string(GL_VERSION));
}

} // namespace orrery::viewer
