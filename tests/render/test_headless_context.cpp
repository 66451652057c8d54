#include <orrery/render/headless_context.hpp>
#include <orrery/render/image.hpp>
#include <orrery/render/test_pattern.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

using namespace orrery::render;

TEST_CASE("the headless context (the backend ORRERY_GL names) is a core context of >= 4.5") {
    auto context = HeadlessContext::create(16, 16);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    CHECK(context->gl_version() >= 45);
    CHECK(context->version_string().find("Core Profile") != std::string::npos);
    CHECK(context->backend() != GlBackend::Auto);
    CHECK_FALSE(context->platform().empty());
    CHECK_FALSE(context->vendor_string().empty());
}

namespace {

// The test pattern drawn under `backend`, or nothing (with the reason) when it does not open.
std::optional<Image> pattern_under(GlBackend backend, int size, std::string& why) {
    auto context = HeadlessContext::create(size, size, backend);
    if (!context) {
        why = context.error().describe();
        return std::nullopt;
    }
    REQUIRE(context->backend() == backend);
    if (context->renderer_string().find("llvmpipe") == std::string::npos) {
        why = "renderer is " + context->renderer_string() + ", not llvmpipe";
        return std::nullopt;
    }
    const auto drawn = draw_test_pattern(size, size);
    REQUIRE_MESSAGE(drawn.ok(), drawn.error().describe());
    return context->read_default_framebuffer();
}

} // namespace

TEST_CASE("EGL and OSMesa give the same pixels on llvmpipe") {
    std::string why;
    const auto egl = pattern_under(GlBackend::Egl, 64, why);
    const auto osmesa = egl ? pattern_under(GlBackend::OSMesa, 64, why) : std::nullopt;
    if (!egl || !osmesa) {
        MESSAGE("skipped: " << why);
        return;
    }
    CHECK(*egl == *osmesa);
    // Not an empty picture: the triangle's top-left corner is there.
    CHECK(egl->at(1, 0) == Image::Pixel{6, 254, 255, 255});
}

TEST_CASE("contexts of two backends cannot be alive at once - one after the other can") {
    {
        auto egl = HeadlessContext::create(8, 8, GlBackend::Egl);
        if (!egl) {
            MESSAGE("skipped: no EGL context: " << egl.error().describe());
            return;
        }
        auto osmesa = HeadlessContext::create(8, 8, GlBackend::OSMesa);
        REQUIRE_FALSE(osmesa.ok());
        CHECK(osmesa.error().message.find("process-wide") != std::string::npos);
        // A second EGL context shares the display; closing it leaves the first one working.
        {
            auto second = HeadlessContext::create(8, 8, GlBackend::Egl);
            REQUIRE_MESSAGE(second.ok(), second.error().describe());
        }
        egl->make_current();
        const auto drawn = draw_test_pattern(8, 8);
        CHECK_MESSAGE(drawn.ok(), drawn.error().describe());
        CHECK(egl->read_default_framebuffer().at(1, 0).b == 255);
    }
    auto osmesa = HeadlessContext::create(8, 8, GlBackend::OSMesa);
    if (!osmesa) {
        MESSAGE("skipped: no OSMesa context: " << osmesa.error().describe());
        return;
    }
    CHECK(osmesa->backend() == GlBackend::OSMesa);
}

TEST_CASE("gl backend names and ORRERY_GL") {
    for (GlBackend b : {GlBackend::Auto, GlBackend::Egl, GlBackend::OSMesa}) {
        CHECK(parse_gl_backend(gl_backend_name(b)) == b);
    }
    CHECK_FALSE(parse_gl_backend("EGL").has_value());
    CHECK_FALSE(parse_gl_backend("").has_value());
    const char* saved = std::getenv("ORRERY_GL");
    const std::string kept = saved != nullptr ? saved : "";
    ::setenv("ORRERY_GL", "osmesa", 1);
    CHECK(gl_backend_from_environment().value() == GlBackend::OSMesa);
    ::setenv("ORRERY_GL", "", 1);
    CHECK(gl_backend_from_environment().value() == GlBackend::Auto);
    ::setenv("ORRERY_GL", "vulkan", 1);
    const auto bad = gl_backend_from_environment();
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().message == "ORRERY_GL must be auto, egl or osmesa, got 'vulkan'");
    CHECK_FALSE(HeadlessContext::create(8, 8).ok());
    if (saved != nullptr) {
        ::setenv("ORRERY_GL", kept.c_str(), 1);
    } else {
        ::unsetenv("ORRERY_GL");
    }
}

TEST_CASE("a triangle drawn by a shader reads back pixel for pixel") {
    constexpr int size = 64;
    auto context = HeadlessContext::create(size, size);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    const auto drawn = draw_test_pattern(size, size);
    REQUIRE_MESSAGE(drawn.ok(), drawn.error().describe());
    const Image image = context->read_default_framebuffer();
    REQUIRE(image.width == size);
    REQUIRE(image.height == size);

    int checked = 0;
    int inside = 0;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const auto expected = expected_test_pattern(size, size, x, y);
            if (!expected.defined) {
                continue;
            }
            ++checked;
            inside += expected.value.b == 255 ? 1 : 0;
            const auto got = image.at(x, y);
            if (!(got == expected.value)) {
                FAIL_CHECK("pixel (" << x << ", " << y << ") is (" << int(got.r) << ", "
                                     << int(got.g) << ", " << int(got.b) << ") but should be ("
                                     << int(expected.value.r) << ", " << int(expected.value.g)
                                     << ", " << int(expected.value.b) << ")");
            }
        }
    }
    // Both halves were actually exercised.
    CHECK(checked > size * size * 8 / 10);
    CHECK(inside > checked / 3);
    CHECK(inside < checked * 2 / 3);
    // The top-left corner is in the triangle, the bottom-right is not: catches a flipped readback.
    CHECK(image.at(1, 0) == Image::Pixel{6, 254, 255, 255});
    CHECK(image.at(size - 1, size - 1) == Image::Pixel{0, 0, 64, 255});
}

TEST_CASE("ORRERY_EGL_DEVICE picks one EGL device, and a bad index is an error naming it") {
    if (std::find(compiled_gl_backends().begin(), compiled_gl_backends().end(), GlBackend::Egl) ==
        compiled_gl_backends().end()) {
        MESSAGE("skipped: this build has no EGL backend");
        return;
    }
    const char* saved = std::getenv("ORRERY_EGL_DEVICE");
    const std::string kept = saved != nullptr ? saved : "";
    ::setenv("ORRERY_EGL_DEVICE", "x", 1);
    auto bad = HeadlessContext::create(8, 8, GlBackend::Egl);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().message.find("ORRERY_EGL_DEVICE must be a device index") !=
          std::string::npos);
    ::setenv("ORRERY_EGL_DEVICE", "4096", 1);
    bad = HeadlessContext::create(8, 8, GlBackend::Egl);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().message.find("ORRERY_EGL_DEVICE=4096") != std::string::npos);
    ::setenv("ORRERY_EGL_DEVICE", "0", 1);
    auto first = HeadlessContext::create(8, 8, GlBackend::Egl);
    if (first) {
        CHECK(first->platform().find("device 0 of ") != std::string::npos);
    } else {
        // No device enumeration here (an EGL without EGL_EXT_device_enumeration), or device 0
        // gives no 4.5 core context: either way the message says so.
        MESSAGE("no context on EGL device 0 here: " << first.error().describe());
        CHECK_FALSE(first.error().message.empty());
    }
    if (saved != nullptr) {
        ::setenv("ORRERY_EGL_DEVICE", kept.c_str(), 1);
    } else {
        ::unsetenv("ORRERY_EGL_DEVICE");
    }
}
