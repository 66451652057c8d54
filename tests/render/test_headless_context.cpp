#include <orrery/render/headless_context.hpp>
#include <orrery/render/image.hpp>
#include <orrery/render/test_pattern.hpp>

#include <doctest/doctest.h>

#include <filesystem>

using namespace orrery::render;

TEST_CASE("OSMesa gives a core context of at least 4.5") {
    auto context = HeadlessContext::create(16, 16);
    REQUIRE_MESSAGE(context.ok(), context.error().describe());
    CHECK(context->gl_version() >= 45);
    CHECK(context->version_string().find("Core Profile") != std::string::npos);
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
