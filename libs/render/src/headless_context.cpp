#include <orrery/render/headless_context.hpp>

#include "headless_backend.hpp"

#include <glad/gl.h>

#include <array>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <orrery/render/debug_output.hpp>

namespace orrery::render {

namespace {

const char* gl_string(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s != nullptr ? s : "";
}

constexpr auto compiled_backends = std::to_array<GlBackend>({
#if ORRERY_HAVE_EGL
    GlBackend::Egl,
#endif
#if ORRERY_HAVE_OSMESA
        GlBackend::OSMesa,
#endif
});

// glad's function pointers are process-wide, so contexts of different backends cannot coexist:
// the live contexts of each backend are counted.
std::mutex live_mutex;
int live_egl = 0;
int live_osmesa = 0;

int& live_count(GlBackend backend) {
    return backend == GlBackend::Egl ? live_egl : live_osmesa;
}

Result<std::unique_ptr<detail::ContextBackend>> open_backend(GlBackend backend, int width,
                                                             int height) {
    const GlBackend other = backend == GlBackend::Egl ? GlBackend::OSMesa : GlBackend::Egl;
    if (live_count(other) > 0) {
        return Error{"", 0,
                     fmt::format("cannot open an {} context while an {} context is alive in this "
                                 "process (the GL function pointers are process-wide)",
                                 gl_backend_name(backend), gl_backend_name(other))};
    }
#if ORRERY_HAVE_EGL
    if (backend == GlBackend::Egl) {
        return detail::create_egl_context(width, height);
    }
#endif
#if ORRERY_HAVE_OSMESA
    if (backend == GlBackend::OSMesa) {
        return detail::create_osmesa_context(width, height);
    }
#endif
    return Error{"", 0,
                 fmt::format("this build of orrery::render has no {} backend (configured without "
                             "{})",
                             gl_backend_name(backend),
                             backend == GlBackend::Egl ? "libegl-dev" : "libosmesa6-dev")};
}

} // namespace

std::string_view gl_backend_name(GlBackend backend) noexcept {
    switch (backend) {
    case GlBackend::Auto:
        return "auto";
    case GlBackend::Egl:
        return "egl";
    case GlBackend::OSMesa:
        return "osmesa";
    }
    return "?";
}

std::optional<GlBackend> parse_gl_backend(std::string_view name) noexcept {
    for (GlBackend b : {GlBackend::Auto, GlBackend::Egl, GlBackend::OSMesa}) {
        if (name == gl_backend_name(b)) {
            return b;
        }
    }
    return std::nullopt;
}

std::span<const GlBackend> compiled_gl_backends() noexcept {
    return compiled_backends;
}

Result<GlBackend> gl_backend_from_environment() {
    const char* text = std::getenv("ORRERY_GL");
    if (text == nullptr || *text == '\0') {
        return GlBackend::Auto;
    }
    if (const auto backend = parse_gl_backend(text)) {
        return *backend;
    }
    return Error{"", 0,
                 fmt::format("ORRERY_GL must be auto, egl or osmesa, got '{}'",
                             std::string_view(text).substr(0, 40))};
}

struct HeadlessContext::Impl {
    std::unique_ptr<detail::ContextBackend> backend;
    GlBackend kind = GlBackend::OSMesa;
    int width = 0;
    int height = 0;
    int version = 0;

    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl() {
        if (backend) {
            backend.reset();
            const std::lock_guard lock(live_mutex);
            --live_count(kind);
        }
    }
};

HeadlessContext::HeadlessContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HeadlessContext::HeadlessContext(HeadlessContext&&) noexcept = default;
HeadlessContext& HeadlessContext::operator=(HeadlessContext&&) noexcept = default;
HeadlessContext::~HeadlessContext() = default;

Result<HeadlessContext> HeadlessContext::create(int width, int height) {
    const Result<GlBackend> backend = gl_backend_from_environment();
    if (!backend) {
        return backend.error();
    }
    return create(width, height, *backend);
}

Result<HeadlessContext> HeadlessContext::create(int width, int height, GlBackend backend) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384) {
        throw PreconditionError(fmt::format(
            "render::HeadlessContext::create(): expected a size in [1, 16384], got {}x{}", width,
            height));
    }
    const std::lock_guard lock(live_mutex);
    std::vector<GlBackend> order;
    if (backend == GlBackend::Auto) {
        order.assign(compiled_backends.begin(), compiled_backends.end());
    } else {
        order.push_back(backend);
    }
    std::string refusals;
    for (const GlBackend kind : order) {
        auto opened = open_backend(kind, width, height);
        if (!opened) {
            refusals += (refusals.empty() ? "" : "; ") + opened.error().message;
            continue;
        }
        auto impl = std::make_unique<Impl>();
        impl->backend = std::move(*opened);
        impl->kind = kind;
        impl->width = width;
        impl->height = height;
        ++live_count(kind);
        const int loaded = gladLoadGL(impl->backend->loader());
        if (loaded == 0) {
            refusals += (refusals.empty() ? "" : "; ") +
                        fmt::format("{}: glad could not load the OpenGL functions",
                                    impl->backend->platform());
            impl->backend.reset();
            --live_count(kind);
            continue;
        }
        impl->version = GLAD_VERSION_MAJOR(loaded) * 10 + GLAD_VERSION_MINOR(loaded);
        // Auto wants the 4.5 core context Orrery is written for (OSMesa may give less).
        if (backend == GlBackend::Auto && kind == GlBackend::Egl && impl->version < 45) {
            refusals += fmt::format("egl gives OpenGL {}.{}, not 4.5", impl->version / 10,
                                    impl->version % 10);
            impl->backend.reset();
            --live_count(kind);
            continue;
        }
        if (gl_debug_default() && GLAD_GL_VERSION_4_3 != 0) {
            enable_gl_debug_output();
        }
        glViewport(0, 0, width, height);
        return HeadlessContext(std::move(impl));
    }
    if (order.empty()) {
        return Error{"", 0, "this build of orrery::render has no headless GL backend"};
    }
    return Error{
        "", 0,
        fmt::format("no headless OpenGL context ({}): {}", gl_backend_name(backend), refusals)};
}

int HeadlessContext::width() const noexcept {
    return impl_->width;
}
int HeadlessContext::height() const noexcept {
    return impl_->height;
}
GlBackend HeadlessContext::backend() const noexcept {
    return impl_->kind;
}
std::string HeadlessContext::platform() const {
    return impl_->backend->platform();
}
int HeadlessContext::gl_version() const noexcept {
    return impl_->version;
}
std::string HeadlessContext::version_string() const {
    return gl_string(GL_VERSION);
}
std::string HeadlessContext::renderer_string() const {
    return gl_string(GL_RENDERER);
}
std::string HeadlessContext::vendor_string() const {
    return gl_string(GL_VENDOR);
}

void HeadlessContext::make_current() {
    impl_->backend->make_current();
}

Image HeadlessContext::read_default_framebuffer() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return read_framebuffer(0, 0, impl_->width, impl_->height);
}

Image read_framebuffer(int x, int y, int width, int height) {
    Image image(width, height);
    const auto row_bytes = static_cast<std::size_t>(width) * 4;
    std::vector<std::uint8_t> bottom_up(row_bytes * static_cast<std::size_t>(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    for (int row = 0; row < height; ++row) {
        const auto src = bottom_up.begin() + static_cast<std::ptrdiff_t>(row_bytes) * row;
        const auto dst =
            image.rgba.begin() + static_cast<std::ptrdiff_t>(row_bytes) * (height - 1 - row);
        std::copy(src, src + static_cast<std::ptrdiff_t>(row_bytes), dst);
    }
    return image;
}

} // namespace orrery::render
