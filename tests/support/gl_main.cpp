// The doctest main of every GL test executable: the tests run, and then any GL error the driver
// reported through debug output during them (<orrery/render/debug_output.hpp>, on in every build
// but Release) fails the executable, even when every check passed. ctest runs one test case per
// process, so the failure is the case's.
//
// Under AddressSanitizer it first pins Mesa's GLX front end and software driver in memory: GLFW's
// glfwTerminate() unloads them, and LeakSanitizer, which reports at exit, can then name neither
// the library nor the function of an allocation they made, so cmake/lsan.supp cannot suppress it
// (the window tests failed with "Indirect leak ... libasan.so+0x78edd3"). Pinned, their frames
// keep their names and the suppressions apply as they do for OSMesa.
//
// --gl=BACKEND (auto, egl, osmesa) runs the tests under that headless backend: it sets ORRERY_GL,
// which HeadlessContext::create() and the programs the tests start (engine) read. ctest's gl-egl
// and gl-osmesa tests pass it (cmake/OrreryTesting.cmake); doctest ignores it.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <string_view>

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#endif

#include <orrery/render/debug_output.hpp>
#include <orrery/render/headless_context.hpp>

int main(int argc, char** argv) {
#if defined(__SANITIZE_ADDRESS__)
    // The window tests load these later, through GLFW, and then find them resident. A library
    // that is not installed is not pinned, and the test runs as it would without this.
    for (const char* library : {"libGLX_mesa.so.0", ORRERY_MESA_SOFTWARE_DRIVER}) {
        if (library[0] != '\0') {
            dlopen(library, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE);
        }
    }
#endif
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg.starts_with("--gl=")) {
            const std::string_view name = arg.substr(5);
            if (!orrery::render::parse_gl_backend(name)) {
                std::fprintf(stderr, "error: --gl must be auto, egl or osmesa, got '%s'\n",
                             argv[i] + 5);
                return 2;
            }
            ::setenv("ORRERY_GL", argv[i] + 5, 1);
        }
    }
    doctest::Context context(argc, argv);
    const int result = context.run();
    if (context.shouldExit()) {
        return result;
    }
    const auto errors = orrery::render::take_gl_errors();
    if (!errors.empty()) {
        std::fprintf(stderr, "FAILED: %zu GL error(s) reported by the driver during the tests:\n",
                     errors.size());
        for (const std::string& e : errors) {
            std::fprintf(stderr, "  %s\n", e.c_str());
        }
        return result != 0 ? result : 1;
    }
    return result;
}
