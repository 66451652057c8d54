#pragma once
// 8-bit RGBA images on the CPU: what a framebuffer reads back into and what textures are made
// from. The render library does no file I/O: decoding and encoding image files is the stage
// library's job (<orrery/stage/image_file.hpp>).

#include <cstdint>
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

} // namespace orrery::render
