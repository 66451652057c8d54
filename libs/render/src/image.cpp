#include <orrery/render/image.hpp>

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>
#include <unistd.h>

namespace orrery::render {

Image::Image(int w, int h)
    : width(w), height(h),
      rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, std::uint8_t{0}) {
    if (w < 0 || h < 0) {
        throw PreconditionError("render::Image::Image(): expected a non-negative size, got " +
                                std::to_string(w) + "x" + std::to_string(h));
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

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

} // namespace

Status write_png(const Image& image, const std::filesystem::path& path) {
    const std::string name = path.string();
    if (image.width <= 0 || image.height <= 0) {
        return Error{name, 0, "cannot write an empty image"};
    }
    std::vector<unsigned char> encoded;
    if (stbi_write_png_to_func(append_bytes, &encoded, image.width, image.height, 4,
                               image.rgba.data(), image.width * 4) == 0) {
        return Error{name, 0, "PNG encoding failed"};
    }
    // Write beside the target and rename, so a reader never sees half a file.
    const std::filesystem::path temp =
        path.string() + ".tmp" + std::to_string(static_cast<long>(::getpid()));
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (f == nullptr) {
        return Error{name, 0, std::string("cannot write: ") + std::strerror(errno)};
    }
    const bool written = std::fwrite(encoded.data(), 1, encoded.size(), f) == encoded.size();
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        return Error{name, 0, "cannot write: disk full or I/O error"};
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        return Error{name, 0, "cannot write: " + ec.message()};
    }
    return Ok{};
}

Result<Image> read_image(const std::filesystem::path& path) {
    int w = 0;
    int h = 0;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (data == nullptr) {
        const char* reason = stbi_failure_reason();
        return Error{path.string(), 0,
                     std::string("cannot decode image: ") +
                         (reason != nullptr ? reason : "unknown")};
    }
    Image image(w, h);
    std::memcpy(image.rgba.data(), data, image.rgba.size());
    stbi_image_free(data);
    return image;
}

} // namespace orrery::render
