#pragma once
// A known picture for checking that a GL context, its shaders and the readback work end to end.

#include <orrery/geometry/result.hpp>
#include <orrery/render/image.hpp>

namespace orrery::render {

/// Draws, into the currently bound framebuffer of size width x height, one triangle with corners
/// at the viewport's bottom-left, top-left and top-right (it covers the half above the diagonal)
/// on a clear colour of (0, 0, 64, 255). Its fragment shader writes, for the pixel in GL column x
/// and GL row y (row 0 at the bottom), the 8-bit colour (4x + 2, 4y + 2, 255, 255) exactly, so a
/// 64 x 64 target holds a gradient that pins down both the shader and the pixel order. Fails when
/// the shaders do not compile or link.
[[nodiscard]] Status draw_test_pattern(int width, int height);

/// What draw_test_pattern() puts at image column x, image row y (y = 0 at the top) of a
/// width x height readback, or nothing for pixels within one pixel of the diagonal edge.
struct ExpectedPixel {
    bool defined = false;
    Image::Pixel value{};
};
[[nodiscard]] ExpectedPixel expected_test_pattern(int width, int height, int x, int y);

} // namespace orrery::render
