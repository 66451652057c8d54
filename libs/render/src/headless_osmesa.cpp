// The OSMesa backend of HeadlessContext: Mesa's off-screen library renders into a buffer of ours.
#include "headless_backend.hpp"

// glad first: it defines the GL types and guards against <GL/gl.h>, which osmesa.h includes.
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <new>
#include <vector>

#include <fmt/format.h>

namespace orrery::render::detail {

namespace {

GLADapiproc osmesa_load(const char* name) {
    // OSMesa hands out plain function pointers; glad wants its own pointer type.
    return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name));
}

class OSMesaBackend final : public ContextBackend {
public:
    OSMesaBackend(OSMesaContext context, int width, int height)
        : context_(context), width_(width), height_(height),
          buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {}
    OSMesaBackend(const OSMesaBackend&) = delete;
    OSMesaBackend& operator=(const OSMesaBackend&) = delete;
    ~OSMesaBackend() override { OSMesaDestroyContext(context_); }

    bool bind() {
        return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) !=
               GL_FALSE;
    }
    void make_current() override { bind(); }
    [[nodiscard]] std::string platform() const override { return "OSMesa"; }
    [[nodiscard]] GLADloadfunc loader() const noexcept override { return osmesa_load; }

private:
    OSMesaContext context_;
    int width_;
    int height_;
    std::vector<unsigned char> buffer_; // the default framebuffer OSMesa renders into
};

} // namespace

Result<std::unique_ptr<ContextBackend>> create_osmesa_context(int width, int height) {
    OSMesaContext context = nullptr;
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
        context = OSMesaCreateContextAttribs(attribs, nullptr);
        if (context != nullptr) {
            break;
        }
    }
    if (context == nullptr) {
        return Error{"", 0,
                     "OSMesa could not create an OpenGL 3.3 or newer core context "
                     "(is libosmesa6 installed and is LIBGL_ALWAYS_SOFTWARE unset?)"};
    }
    std::unique_ptr<OSMesaBackend> backend;
    try {
        backend = std::make_unique<OSMesaBackend>(context, width, height);
    } catch (const std::bad_alloc&) {
        OSMesaDestroyContext(context); // the backend that would own it was never made
        return Error{
            "", 0,
            fmt::format("out of memory for a {}x{} picture (its colour buffer alone is "
                        "{} MiB)",
                        width, height,
                        (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) >>
                            20)};
    }
    if (!backend->bind()) {
        return Error{"", 0,
                     fmt::format("OSMesaMakeCurrent failed for a {}x{} buffer", width, height)};
    }
    // OSMesa's buffer is bottom-up like GL's; keep y pointing up so readback is uniform.
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    return std::unique_ptr<ContextBackend>(std::move(backend));
}

} // namespace orrery::render::detail
