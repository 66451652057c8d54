#pragma once
// PNG files for the tests' golden images and debugging output. Test code only: the libraries read
// and write image files through stage (<orrery/stage/image_file.hpp>); the render and postfx tests
// build without stage, so the suite has its own two stb calls.

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>
#include <filesystem>
#include <optional>

#include <orrery/render/image.hpp>

namespace orrery::testing {

/// The image at `path` as RGBA8, or nothing when it is missing or does not decode.
inline std::optional<render::Image> read_png(const std::filesystem::path& path) {
    int w = 0;
    int h = 0;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) {
        return std::nullopt;
    }
    render::Image image(w, h);
    std::memcpy(image.rgba.data(), data, image.rgba.size());
    stbi_image_free(data);
    return image;
}

/// Writes `image` to `path` (not atomically: test output). Returns whether it worked.
inline bool write_png(const render::Image& image, const std::filesystem::path& path) {
    return stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(),
                          image.width * 4) != 0;
}

} // namespace orrery::testing
