#include <orrery/stage/image_file.hpp>

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.hpp"

namespace orrery::stage {

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

std::string stb_reason() {
    const char* reason = stbi_failure_reason();
    return reason != nullptr ? reason : "unknown error";
}

} // namespace

Result<render::Image> decode_image(std::span<const std::byte> bytes, std::string_view name) {
    const std::string file(name);
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        return Error{file, 0, "image file is larger than 2 GiB"};
    }
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = static_cast<int>(bytes.size());
    int width = 0;
    int height = 0;
    int channels = 0;
    // The header first: a size too large to decode is named as such, before any allocation.
    if (stbi_info_from_memory(data, length, &width, &height, &channels) == 0) {
        return Error{file, 0, fmt::format("not a readable image: {}", stb_reason())};
    }
    if (width < 1 || height < 1 || width > max_image_side || height > max_image_side) {
        return Error{file, 0,
                     fmt::format("image is {}x{}; at most {} pixels a side are supported", width,
                                 height, max_image_side)};
    }
    stbi_uc* pixels = stbi_load_from_memory(data, length, &width, &height, &channels, 4);
    if (pixels == nullptr) {
        return Error{file, 0, fmt::format("cannot decode image: {}", stb_reason())};
    }
    render::Image image(width, height);
    std::memcpy(image.rgba.data(), pixels, image.rgba.size());
    stbi_image_free(pixels);
    return image;
}

Result<render::Image> read_image(const std::filesystem::path& path) {
    const std::string name = path.string();
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
        return Error{name, 0, fmt::format("cannot read image: {}", std::strerror(errno))};
    }
    if (!S_ISREG(info.st_mode)) {
        return Error{name, 0, "cannot read image: not a regular file"};
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return Error{name, 0, fmt::format("cannot read image: {}", std::strerror(errno))};
    }
    std::vector<std::byte> bytes(static_cast<std::size_t>(info.st_size));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (in.gcount() != static_cast<std::streamsize>(bytes.size())) {
        return Error{name, 0, "cannot read image: the file changed size while being read"};
    }
    return decode_image(bytes, name);
}

Status write_png(const render::Image& image, const std::filesystem::path& path) {
    const std::string name = path.string();
    if (image.width <= 0 || image.height <= 0) {
        return Error{name, 0, "cannot write an empty image"};
    }
    std::vector<unsigned char> encoded;
    if (stbi_write_png_to_func(append_bytes, &encoded, image.width, image.height, 4,
                               image.rgba.data(), image.width * 4) == 0) {
        return Error{name, 0, "PNG encoding failed"};
    }
    return write_file_atomically(path, std::as_bytes(std::span(encoded)));
}

} // namespace orrery::stage
