#include <orrery/render/image.hpp>

#include <fmt/format.h>

namespace orrery::render {

Image::Image(int w, int h)
    : width(w), height(h),
      rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, std::uint8_t{0}) {
    if (w < 0 || h < 0) {
        throw PreconditionError(
            fmt::format("render::Image::Image(): expected a non-negative size, got {}x{}", w, h));
    }
}

Image::Pixel Image::at(int x, int y) const {
    const auto i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                   4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void Image::set(int x, int y, Pixel p) {
    const auto i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                   4;
    rgba[i] = p.r;
    rgba[i + 1] = p.g;
    rgba[i + 2] = p.b;
    rgba[i + 3] = p.a;
}

} // namespace orrery::render
