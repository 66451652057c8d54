#pragma once
// A GLFW window with an OpenGL 4.5 core context, current on the calling thread, with the glad
// loader initialised for it (through glfwGetProcAddress), so the render library's GL calls go to
// this window. In every build but Release the context is a debug context with GL debug output on
// (<orrery/render/debug_output.hpp>).

#include <memory>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include <orrery/geometry/result.hpp>

struct GLFWwindow;

namespace orrery::viewer {

/// Why no window can be opened here, when that is clear before trying: no DISPLAY and no
/// WAYLAND_DISPLAY. Empty when a display is named (opening may still fail).
[[nodiscard]] std::optional<std::string> missing_display();

class GlWindow {
public:
    /// Initialises GLFW, opens a width x height window titled `title` with a 4.5 core context
    /// (vsync when `vsync`), makes it current and loads GL. Fails with GLFW's own explanation.
    /// Only one GlWindow may exist at a time (it owns GLFW's global state).
    [[nodiscard]] static Result<GlWindow> open(int width, int height, const std::string& title,
                                               bool vsync);

    GlWindow(GlWindow&&) noexcept;
    GlWindow& operator=(GlWindow&&) noexcept;
    GlWindow(const GlWindow&) = delete;
    GlWindow& operator=(const GlWindow&) = delete;
    ~GlWindow();

    [[nodiscard]] GLFWwindow* handle() const noexcept;
    /// The drawable size in pixels (can differ from the window size on high-DPI screens; 0 x 0
    /// while minimised).
    [[nodiscard]] glm::ivec2 framebuffer_size() const;
    [[nodiscard]] bool should_close() const;
    void request_close();
    void swap_buffers();
    /// Asks the window system for a new client size (as a user dragging the border would); the
    /// framebuffer size follows once the events are processed.
    void set_size(int width, int height);
    /// GL_RENDERER and GL_VERSION of the context.
    [[nodiscard]] std::string renderer_string() const;

private:
    struct Impl;
    explicit GlWindow(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace orrery::viewer
