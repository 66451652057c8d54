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

TEST_CASE("PNG write and read round-trip exactly, and leave no temporary file") {
    Image image(5, 3);
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 5; ++x) {
            image.set(x, y,
                      {static_cast<std::uint8_t>(40 * x), static_cast<std::uint8_t>(80 * y), 7,
                       static_cast<std::uint8_t>(255 - x)});
        }
    }
    const std::filesystem::path dir = ORRERY_TEST_OUTPUT_DIR;
    const auto path = dir / "roundtrip.png";
    const auto written = write_png(image, path);
    REQUIRE_MESSAGE(written.ok(), written.error().describe());
    const auto back = read_image(path);
    REQUIRE_MESSAGE(back.ok(), back.error().describe());
    CHECK(*back == image);
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        CHECK(entry.path().string().find(".tmp") == std::string::npos);
    }
}

TEST_CASE("writing a PNG into a missing folder is an error naming the file") {
    const auto status = write_png(Image(2, 2), "/nonexistent-folder/x.png");
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().file == "/nonexistent-folder/x.png");
    CHECK(status.error().message.find("cannot write") == 0);
}

TEST_CASE("reading a file that is not an image names the file") {
    const auto result = read_image(ORRERY_SOURCE_DIR "/CMakeLists.txt");
    REQUIRE_FALSE(result.ok());
    CHECK(result.error().describe().find("CMakeLists.txt: cannot decode image") !=
          std::string::npos);
}
