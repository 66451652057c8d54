// The doctest main of every GL test executable: the tests run, and then any GL error the driver
// reported through debug output during them (<orrery/render/debug_output.hpp>, on in every build
// but Release) fails the executable, even when every check passed. ctest runs one test case per
// process, so the failure is the case's.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>

#include <orrery/render/debug_output.hpp>

int main(int argc, char** argv) {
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
