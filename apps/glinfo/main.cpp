// orrery-glinfo: reports the OpenGL context OSMesa gives this machine and renders the test pattern,
// the quickest way to see that headless rendering works.
#include <orrery/render/headless_context.hpp>
#include <orrery/render/test_pattern.hpp>
#include <orrery/stage/image_file.hpp>

#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
    if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        std::puts(
            "usage: orrery-glinfo [OUT.png]\n"
            "Creates an OSMesa OpenGL core context, prints its version and renderer, and, given\n"
            "OUT.png, renders the 64x64 test pattern (one shaded triangle) into it.");
        return 0;
    }
    auto context = orrery::render::HeadlessContext::create(64, 64);
    if (!context) {
        std::fprintf(stderr, "orrery-glinfo: error: %s\n", context.error().describe().c_str());
        return 2;
    }
    std::printf("GL_VERSION:  %s\nGL_RENDERER: %s\n", context->version_string().c_str(),
                context->renderer_string().c_str());
    if (argc > 1) {
        const auto drawn = orrery::render::draw_test_pattern(64, 64);
        const auto written =
            drawn ? orrery::stage::write_png(context->read_default_framebuffer(), argv[1]) : drawn;
        if (!written) {
            std::fprintf(stderr, "orrery-glinfo: error: %s\n", written.error().describe().c_str());
            return 2;
        }
        std::printf("wrote %s\n", argv[1]);
    }
    return 0;
}
