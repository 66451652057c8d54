#include <orrery/render/headless_context.hpp>

// glad first: it defines the GL types and guards against <GL/gl.h>, which osmesa.h includes.
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <new>
#include <string>

#include <fmt/format.h>

#include <orrery/render/debug_output.hpp>
#include <vector>

namespace orrery::render {

namespace {

GLADapiproc osmesa_load(const char* name) {
    // OSMesa hands out plain function pointers; glad wants its own pointer type.
    return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name));
}

const char* gl_string(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s != nullptr ? s : "";
}

} // namespace

struct HeadlessContext::Impl {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer; // the default framebuffer OSMesa renders into
    int width = 0;
    int height = 0;
    int version = 0;

    ~Impl() {
        if (context != nullptr) {
            OSMesaDestroyContext(context);
        }
    }
};

HeadlessContext::HeadlessContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HeadlessContext::HeadlessContext(HeadlessContext&&) noexcept = default;
HeadlessContext& HeadlessContext::operator=(HeadlessContext&&) noexcept = default;
HeadlessContext::~HeadlessContext() = default;

Result<HeadlessContext> HeadlessContext::create(int width, int height) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384) {
        throw PreconditionError(fmt::format(
            "render::HeadlessContext::create(): expected a size in [1, 16384], got {}x{}", width,
            height));
    }
    auto impl = std::make_unique<Impl>();
    // Newest first: OSMesa returns a context of at least the requested version or nothing.
    static constexpr int versions[][2] = {{4, 6}, {4, 5}, {4, 3}, {4, 1}, {3, 3}};
    for (const auto& v : versions) {
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               24,
                               OSMESA_STENCIL_BITS,
                               8,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               v[0],
                               OSMESA_CONTEXT_MINOR_VERSION,
                               v[1],
                               0};
        impl->context = OSMesaCreateContextAttribs(attribs, nullptr);
        if (impl->context != nullptr) {
            break;
        }
    }
    if (impl->context == nullptr) {
        return Error{"", 0,
                     "OSMesa could not create an OpenGL 3.3 or newer core context "
                     "(is libosmesa6 installed and is LIBGL_ALWAYS_SOFTWARE unset?)"};
    }
    impl->width = width;
    impl->height = height;
    const std::size_t buffer_bytes =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    try {
        impl->buffer.resize(buffer_bytes);
    } catch (const std::bad_alloc&) {
        return Error{"", 0,
                     fmt::format("out of memory for a {}x{} picture (its colour buffer alone is "
                                 "{} MiB)",
                                 width, height, buffer_bytes >> 20)};
    }
    if (OSMesaMakeCurrent(impl->context, impl->buffer.data(), GL_UNSIGNED_BYTE, width, height) ==
        GL_FALSE) {
        return Error{"", 0,
                     fmt::format("OSMesaMakeCurrent failed for a {}x{} buffer", width, height)};
    }
    const int loaded = gladLoadGL(osmesa_load);
    if (loaded == 0) {
        return Error{"", 0,
                     "glad could not load the OpenGL functions through OSMesaGetProcAddress"};
    }
    impl->version = GLAD_VERSION_MAJOR(loaded) * 10 + GLAD_VERSION_MINOR(loaded);
    if (gl_debug_default() && GLAD_GL_VERSION_4_3 != 0) {
        enable_gl_debug_output();
    }
    // OSMesa's buffer is bottom-up like GL's; keep y pointing up so readback is uniform.
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    glViewport(0, 0, width, height);
    return HeadlessContext(std::move(impl));
}

int HeadlessContext::width() const noexcept {
    return impl_->width;
}
int HeadlessContext::height() const noexcept {
    return impl_->height;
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

void HeadlessContext::make_current() {
    OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                      impl_->height);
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
