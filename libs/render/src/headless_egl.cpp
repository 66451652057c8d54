// The EGL backend of HeadlessContext: a 4.5 core context on a pbuffer, without any window system.
// Displays are tried in this order:
//  1. the GPU devices of EGL_EXT_platform_device (NVIDIA's driver, Mesa's DRM render nodes),
//  2. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless: a GPU Mesa can open, else
//     llvmpipe),
//  3. software devices (EGL_MESA_device_software),
//  4. eglGetDisplay(EGL_DEFAULT_DISPLAY), for an EGL without the platform extensions.
// ORRERY_EGL_DEVICE=I takes device I of the enumeration and nothing else (one GPU per process).
#include "headless_backend.hpp"

#include <glad/gl.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <charconv>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace orrery::render::detail {

namespace {

GLADapiproc egl_load(const char* name) {
    return reinterpret_cast<GLADapiproc>(eglGetProcAddress(name));
}

std::string egl_error_name(EGLint code) {
    switch (code) {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
        return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
        return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
        return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
        return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
        return "EGL_CONTEXT_LOST";
    default:
        return fmt::format("EGL error 0x{:04x}", code);
    }
}

bool has_extension(const char* list, std::string_view name) {
    if (list == nullptr) {
        return false;
    }
    std::string_view rest(list);
    while (!rest.empty()) {
        const std::size_t end = rest.find(' ');
        if (rest.substr(0, end) == name) {
            return true;
        }
        if (end == std::string_view::npos) {
            break;
        }
        rest.remove_prefix(end + 1);
    }
    return false;
}

// Displays stay initialised for the rest of the process, never eglTerminate()d: eglInitialize is
// not reference counted (terminating would pull the display from under another HeadlessContext
// on it), initialising is slow, and Mesa unloads its driver on eglTerminate, after which a leak
// checker (the asan preset's LSan) can no longer name the driver's own blocks to suppress them.
bool initialise_display(EGLDisplay display, EGLint& major, EGLint& minor) {
    return eglInitialize(display, &major, &minor) == EGL_TRUE;
}

class EglBackend final : public ContextBackend {
public:
    EglBackend(EGLDisplay display, std::string platform)
        : display_(display), platform_(std::move(platform)) {}
    EglBackend(const EglBackend&) = delete;
    EglBackend& operator=(const EglBackend&) = delete;
    ~EglBackend() override {
        if (eglGetCurrentContext() == context_ && context_ != EGL_NO_CONTEXT) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        if (context_ != EGL_NO_CONTEXT) {
            eglDestroyContext(display_, context_);
        }
        if (surface_ != EGL_NO_SURFACE) {
            eglDestroySurface(display_, surface_);
        }
    }

    // Config, pbuffer, context, current: the message says which step EGL refused.
    Status open(int width, int height) {
        if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE) {
            return fail("eglBindAPI(EGL_OPENGL_API)");
        }
        const EGLint wanted[] = {EGL_SURFACE_TYPE,
                                 EGL_PBUFFER_BIT,
                                 EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_BIT,
                                 EGL_RED_SIZE,
                                 8,
                                 EGL_GREEN_SIZE,
                                 8,
                                 EGL_BLUE_SIZE,
                                 8,
                                 EGL_ALPHA_SIZE,
                                 8,
                                 EGL_DEPTH_SIZE,
                                 24,
                                 EGL_STENCIL_SIZE,
                                 8,
                                 EGL_NONE};
        EGLint count = 0;
        if (eglChooseConfig(display_, wanted, nullptr, 0, &count) == EGL_FALSE || count < 1) {
            return fail("no EGL config with a pbuffer, OpenGL, RGBA8, depth 24 and stencil 8");
        }
        std::vector<EGLConfig> configs(static_cast<std::size_t>(count));
        eglChooseConfig(display_, wanted, configs.data(), count, &count);
        // EGL sorts deeper colour first; take exactly RGBA8, depth 24, no multisampling, as
        // OSMesa's buffer is, so both backends give the same pixels.
        EGLConfig chosen = nullptr;
        for (EGLConfig config : configs) {
            const auto attrib = [&](EGLint name) {
                EGLint value = -1;
                eglGetConfigAttrib(display_, config, name, &value);
                return value;
            };
            if (attrib(EGL_RED_SIZE) == 8 && attrib(EGL_GREEN_SIZE) == 8 &&
                attrib(EGL_BLUE_SIZE) == 8 && attrib(EGL_ALPHA_SIZE) == 8 &&
                attrib(EGL_DEPTH_SIZE) == 24 && attrib(EGL_SAMPLES) == 0) {
                chosen = config;
                break;
            }
        }
        if (chosen == nullptr) {
            return fail("no EGL config with exactly RGBA8, depth 24 and no multisampling");
        }
        const EGLint pbuffer[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        surface_ = eglCreatePbufferSurface(display_, chosen, pbuffer);
        if (surface_ == EGL_NO_SURFACE) {
            return fail(fmt::format("eglCreatePbufferSurface({}x{})", width, height));
        }
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  4,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_NONE};
        context_ = eglCreateContext(display_, chosen, EGL_NO_CONTEXT, attribs);
        if (context_ == EGL_NO_CONTEXT) {
            return fail("eglCreateContext(OpenGL 4.5 core)");
        }
        if (eglMakeCurrent(display_, surface_, surface_, context_) == EGL_FALSE) {
            return fail("eglMakeCurrent");
        }
        return Ok{};
    }

    void make_current() override { eglMakeCurrent(display_, surface_, surface_, context_); }
    [[nodiscard]] std::string platform() const override { return platform_; }
    [[nodiscard]] GLADloadfunc loader() const noexcept override { return egl_load; }

private:
    Error fail(std::string_view what) const {
        return Error{
            "", 0,
            fmt::format("{}: {} failed ({})", platform_, what, egl_error_name(eglGetError()))};
    }

    EGLDisplay display_;
    std::string platform_;
    EGLSurface surface_ = EGL_NO_SURFACE;
    EGLContext context_ = EGL_NO_CONTEXT;
};

struct Candidate {
    EGLenum platform = 0; // 0: eglGetDisplay(EGL_DEFAULT_DISPLAY)
    void* native = nullptr;
    std::string name; // what HeadlessContext::platform() says after "EGL 1.5 (vendor), "
};

// ORRERY_EGL_DEVICE: unset = none; else a device index, or an Error.
Result<std::optional<long>> device_from_environment() {
    const char* text = std::getenv("ORRERY_EGL_DEVICE");
    if (text == nullptr || *text == '\0') {
        return std::optional<long>{};
    }
    const std::string_view s(text);
    long index = -1;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), index);
    if (ec != std::errc{} || end != s.data() + s.size() || index < 0) {
        return Error{"", 0,
                     fmt::format("ORRERY_EGL_DEVICE must be a device index (0, 1, ...), got '{}'",
                                 s.substr(0, 40))};
    }
    return std::optional<long>(index);
}

Result<std::vector<Candidate>> candidates() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    const bool platforms = has_extension(client, "EGL_EXT_platform_base") && get_platform_display;
    std::vector<Candidate> hardware, software;
    std::vector<EGLDeviceEXT> devices;
    if (platforms && has_extension(client, "EGL_EXT_platform_device") &&
        has_extension(client, "EGL_EXT_device_enumeration")) {
        auto query_devices =
            reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
            eglGetProcAddress("eglQueryDeviceStringEXT"));
        EGLint count = 0;
        if (query_devices && query_string && query_devices(0, nullptr, &count) == EGL_TRUE &&
            count > 0) {
            devices.resize(static_cast<std::size_t>(count));
            query_devices(count, devices.data(), &count);
            devices.resize(static_cast<std::size_t>(count));
        }
        for (std::size_t i = 0; i < devices.size(); ++i) {
            const bool is_software =
                has_extension(query_string(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software");
            Candidate c{EGL_PLATFORM_DEVICE_EXT, devices[i],
                        fmt::format("device {} of {}{} (EGL_EXT_platform_device)", i,
                                    devices.size(), is_software ? ", software" : "")};
            (is_software ? software : hardware).push_back(std::move(c));
        }
    }
    const Result<std::optional<long>> wanted = device_from_environment();
    if (!wanted) {
        return wanted.error();
    }
    if (*wanted) {
        const long index = **wanted;
        if (static_cast<std::size_t>(index) >= devices.size()) {
            return Error{"", 0,
                         fmt::format("ORRERY_EGL_DEVICE={}, but EGL lists {} device(s) (needs "
                                     "EGL_EXT_platform_device and EGL_EXT_device_enumeration)",
                                     index, devices.size())};
        }
        for (auto* list : {&hardware, &software}) {
            for (const Candidate& c : *list) {
                if (c.native == devices[static_cast<std::size_t>(index)]) {
                    return std::vector<Candidate>{c};
                }
            }
        }
    }
    std::vector<Candidate> out = std::move(hardware);
    if (platforms && has_extension(client, "EGL_MESA_platform_surfaceless")) {
        out.push_back({EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "surfaceless platform"});
    }
    out.insert(out.end(), software.begin(), software.end());
    out.push_back({0, nullptr, "default display"});
    return out;
}

} // namespace

Result<std::unique_ptr<ContextBackend>> create_egl_context(int width, int height) {
    const Result<std::vector<Candidate>> tried = candidates();
    if (!tried) {
        return tried.error();
    }
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    std::string refusals;
    for (const Candidate& c : *tried) {
        const EGLDisplay display = c.platform == 0
                                       ? eglGetDisplay(EGL_DEFAULT_DISPLAY)
                                       : get_platform_display(c.platform, c.native, nullptr);
        EGLint major = 0;
        EGLint minor = 0;
        if (display == EGL_NO_DISPLAY || !initialise_display(display, major, minor)) {
            refusals += fmt::format("; {}: no display ({})", c.name, egl_error_name(eglGetError()));
            continue;
        }
        const char* vendor = eglQueryString(display, EGL_VENDOR);
        auto backend = std::make_unique<EglBackend>(
            display, fmt::format("EGL {}.{} ({}), {}", major, minor,
                                 vendor != nullptr ? vendor : "unknown vendor", c.name));
        if (Status opened = backend->open(width, height); !opened) {
            refusals += "; " + opened.error().message;
            continue;
        }
        return std::unique_ptr<ContextBackend>(std::move(backend));
    }
    return Error{"", 0, "EGL could not create an OpenGL 4.5 core context on a pbuffer" + refusals};
}

} // namespace orrery::render::detail
