// orrery-glinfo: lists every headless OpenGL backend this machine can open (EGL, OSMesa) and what
// each gives (platform, vendor, renderer, version), and renders the test pattern with one of them:
// the quickest way to see that headless rendering works, and on which device.
#include <orrery/render/headless_context.hpp>
#include <orrery/render/test_pattern.hpp>
#include <orrery/stage/image_file.hpp>

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace {

namespace render = orrery::render;

constexpr const char* usage =
    "usage: orrery-glinfo [--gl auto|egl|osmesa] [OUT.png]\n"
    "Opens each headless OpenGL backend in turn (egl: EGL_EXT_platform_device or Mesa's\n"
    "surfaceless platform; osmesa: Mesa's off-screen library) and prints what it gives: the\n"
    "platform, GL_VENDOR, GL_RENDERER and GL_VERSION, or why it cannot be opened; then the\n"
    "backend --gl auto picks. Given OUT.png, renders the 64x64 test pattern (one shaded\n"
    "triangle) into it with the backend --gl names (default: the environment variable\n"
    "ORRERY_GL, else auto).\n"
    "Environment: ORRERY_GL (the default backend), ORRERY_EGL_DEVICE=I (EGL device I only).\n"
    "Exit status: 0 when a backend opened (and OUT.png was written), 2 otherwise.\n\n"
    "options:\n"
    "  --gl NAME   the backend for OUT.png: auto, egl or osmesa\n"
    "  -h, --help  this text\n"
    "  --version   print the version (orrery-glinfo (Orrery) X.Y.Z) and exit\n";

int bad(const std::string& message) {
    std::fprintf(stderr, "orrery-glinfo: error: %s\n", message.c_str());
    return 2;
}

void describe(const render::HeadlessContext& c) {
    std::printf("  platform:    %s\n  GL_VENDOR:   %s\n  GL_RENDERER: %s\n  GL_VERSION:  %s\n",
                c.platform().c_str(), c.vendor_string().c_str(), c.renderer_string().c_str(),
                c.version_string().c_str());
}

} // namespace

int main(int argc, char** argv) {
    std::optional<render::GlBackend> chosen;
    const char* out = nullptr;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(usage, stdout);
            return 0;
        }
        if (a == "--version") {
            std::puts("orrery-glinfo (Orrery) " ORRERY_VERSION);
            return 0;
        }
        if (a == "--gl") {
            if (i + 1 >= argc || !(chosen = render::parse_gl_backend(argv[i + 1]))) {
                return bad("--gl needs auto, egl or osmesa (see orrery-glinfo --help)");
            }
            ++i;
        } else if (!a.empty() && a[0] == '-') {
            return bad("unknown option '" + std::string(a.substr(0, 40)) +
                       "' (see orrery-glinfo --help)");
        } else if (out == nullptr) {
            out = argv[i];
        } else {
            return bad("more than one OUT.png (see orrery-glinfo --help)");
        }
    }

    int opened = 0;
    for (const render::GlBackend b : render::compiled_gl_backends()) {
        std::printf("%s:\n", std::string(render::gl_backend_name(b)).c_str());
        auto context = render::HeadlessContext::create(64, 64, b);
        if (!context) {
            std::printf("  not available: %s\n", context.error().describe().c_str());
            continue;
        }
        ++opened;
        describe(*context);
    }
    {
        auto context = render::HeadlessContext::create(64, 64, render::GlBackend::Auto);
        std::printf("auto: %s\n",
                    context ? std::string(render::gl_backend_name(context->backend())).c_str()
                            : "none");
    }
    if (opened == 0) {
        return bad("no headless OpenGL backend could be opened");
    }
    if (out == nullptr) {
        return 0;
    }
    if (!chosen) {
        const auto from_environment = render::gl_backend_from_environment();
        if (!from_environment) {
            return bad(from_environment.error().describe());
        }
        chosen = *from_environment;
    }
    auto context = render::HeadlessContext::create(64, 64, *chosen);
    if (!context) {
        return bad(context.error().describe());
    }
    const auto drawn = render::draw_test_pattern(64, 64);
    const auto written =
        drawn ? orrery::stage::write_png(context->read_default_framebuffer(), out) : drawn;
    if (!written) {
        return bad(written.error().describe());
    }
    std::printf("wrote %s with %s\n", out,
                std::string(render::gl_backend_name(context->backend())).c_str());
    return 0;
}
