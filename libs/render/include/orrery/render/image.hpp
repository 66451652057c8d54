#pragma once
// 8-bit RGBA images on the CPU: what a framebuffer reads back into and what PNG files hold.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <orrery/geometry/result.hpp>

namespace orrery::render {

/// An 8-bit RGBA image, rows top to bottom (the PNG order, not GL's bottom-up order).
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; ///< width * height * 4 bytes

    Image() = default;
    Image(int w, int h);

    struct Pixel {
        std::uint8_t r, g, b, a;
        friend bool operator==(const Pixel&, const Pixel&) = default;
    };
    /// The pixel at column x, row y (y = 0 is the top row). Precondition: inside the image.
    [[nodiscard]] Pixel at(int x, int y) const;
    void set(int x, int y, Pixel p);

    friend bool operator==(const Image&, const Image&) = default;
};

/// Writes `image` as a PNG. The file appears whole or not at all: it is written to a temporary file
/// in the same folder and renamed over `path`.
[[nodiscard]] Status write_png(const Image& image, const std::filesystem::path& path);

/// Reads a PNG (or any format stb_image decodes) as RGBA8.
[[nodiscard]] Result<Image> read_image(const std::filesystem::path& path);

} // namespace orrery::render
