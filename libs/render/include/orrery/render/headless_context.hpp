#pragma once
// An off-screen OpenGL core context without a window, with the glad loader initialised for it.
// This is how every GL test, benchmark and `engine --headless` run gets a context. Two backends:
//  - EGL (libEGL): a GPU through EGL_EXT_platform_device (NVIDIA, Mesa's DRM devices) or Mesa's
//    surfaceless platform (llvmpipe on a machine without a GPU), rendering into a pbuffer;
//  - OSMesa: Mesa's off-screen library (llvmpipe, CPU only; Mesa 25.1 removed it).
// On llvmpipe both render the same pixels.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <orrery/geometry/result.hpp>
#include <orrery/render/image.hpp>

namespace orrery::render {

/// Which library makes the context. Auto: EGL when it gives a 4.5 core context, else OSMesa.
enum class GlBackend { Auto, Egl, OSMesa };

/// "auto", "egl" or "osmesa".
[[nodiscard]] std::string_view gl_backend_name(GlBackend backend) noexcept;
/// The backend spelt `name` ("auto", "egl", "osmesa"), or nothing.
[[nodiscard]] std::optional<GlBackend> parse_gl_backend(std::string_view name) noexcept;
/// The backends this build of the library was compiled with (Egl and/or OSMesa), in the order
/// Auto tries them.
[[nodiscard]] std::span<const GlBackend> compiled_gl_backends() noexcept;
/// The backend named by the environment variable ORRERY_GL (how the tests and benchmarks are run
/// under each backend): Auto when it is unset or empty, an Error naming the variable and its value
/// when it names no backend.
[[nodiscard]] Result<GlBackend> gl_backend_from_environment();

class HeadlessContext {
public:
    /// Creates a core-profile context with a width x height RGBA8 default framebuffer, a 24-bit
    /// depth and an 8-bit stencil buffer, makes it current and loads the GL functions.
    ///  - EGL: a 4.5 core context on a pbuffer. The display is the first GPU device of
    ///    EGL_EXT_platform_device, else Mesa's surfaceless platform, else a software device; the
    ///    environment variable ORRERY_EGL_DEVICE=I picks device I of the enumeration instead.
    ///  - OSMesa: the newest core version OSMesa offers (4.5 with Debian 12's Mesa, at least 3.3).
    /// Contexts of different backends cannot be alive at the same time in one process (the GL
    /// function pointers are process-wide): that is an Error too. Fails with a message naming what
    /// the backend refused. Precondition: width and height in [1, 16384].
    static Result<HeadlessContext> create(int width, int height, GlBackend backend);
    /// create() with the backend gl_backend_from_environment() names (Auto when ORRERY_GL is
    /// unset).
    static Result<HeadlessContext> create(int width, int height);

    HeadlessContext(HeadlessContext&&) noexcept;
    HeadlessContext& operator=(HeadlessContext&&) noexcept;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    ~HeadlessContext();

    [[nodiscard]] int width() const noexcept;
    [[nodiscard]] int height() const noexcept;
    /// The backend that made the context: Egl or OSMesa, never Auto.
    [[nodiscard]] GlBackend backend() const noexcept;
    /// Where the context comes from, e.g. "EGL 1.5 (Mesa Project), surfaceless platform",
    /// "EGL 1.5 (NVIDIA), device 0 of 2 (EGL_EXT_platform_device)", "OSMesa".
    [[nodiscard]] std::string platform() const;
    /// Major * 10 + minor of the context, e.g. 45.
    [[nodiscard]] int gl_version() const noexcept;
    /// GL_VERSION, GL_RENDERER and GL_VENDOR, e.g. "4.5 (Core Profile) Mesa 22.3.6",
    /// "llvmpipe (...)", "Mesa/X.org".
    [[nodiscard]] std::string version_string() const;
    [[nodiscard]] std::string renderer_string() const;
    [[nodiscard]] std::string vendor_string() const;

    /// Makes this context current on the calling thread (create() already did).
    void make_current();

    /// Reads the default framebuffer back as an image (top row first). Waits for rendering to
    /// finish.
    [[nodiscard]] Image read_default_framebuffer() const;

private:
    struct Impl;
    explicit HeadlessContext(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Reads back a rectangle of the framebuffer currently bound for reading (GL_READ_FRAMEBUFFER,
/// colour attachment 0 or the default back buffer), converting GL's bottom-up rows to top-down.
[[nodiscard]] Image read_framebuffer(int x, int y, int width, int height);

} // namespace orrery::render
