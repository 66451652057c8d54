#include <orrery/stage/image_file.hpp>

#include <spng.h>
#include <stb_image.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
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

Result<std::vector<std::byte>> encode_png(const render::Image& image, int level) {
    if (image.width <= 0 || image.height <= 0) {
        return Error{"", 0, "cannot write an empty image"};
    }
    if (level < 0 || level > 9) {
        throw PreconditionError(
            fmt::format("stage::encode_png(): expected a level in [0, 9], got {}", level));
    }
    struct Context {
        spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
        ~Context() { spng_ctx_free(ctx); }
    } context;
    if (context.ctx == nullptr) {
        return Error{"", 0, "PNG encoding failed: out of memory"};
    }
    spng_ctx* ctx = context.ctx;
    spng_ihdr ihdr{};
    ihdr.width = static_cast<std::uint32_t>(image.width);
    ihdr.height = static_cast<std::uint32_t>(image.height);
    ihdr.bit_depth = 8;
    ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    int status = spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
    if (status == 0) {
        status = spng_set_option(ctx, SPNG_IMG_COMPRESSION_LEVEL, level);
    }
    if (status == 0) {
        // No row filters: on rendered frames (mostly flat space) and on the demo's textures the
        // unfiltered rows compress smaller *and* 3-4x faster than libspng's adaptive choice.
        status = spng_set_option(ctx, SPNG_FILTER_CHOICE, SPNG_DISABLE_FILTERING);
    }
    if (status == 0) {
        status = spng_set_ihdr(ctx, &ihdr);
    }
    if (status == 0) {
        status = spng_encode_image(ctx, image.rgba.data(), image.rgba.size(), SPNG_FMT_PNG,
                                   SPNG_ENCODE_FINALIZE);
    }
    if (status != 0) {
        return Error{"", 0, fmt::format("PNG encoding failed: {}", spng_strerror(status))};
    }
    std::size_t size = 0;
    void* png = spng_get_png_buffer(ctx, &size, &status);
    if (png == nullptr) {
        return Error{"", 0, fmt::format("PNG encoding failed: {}", spng_strerror(status))};
    }
    std::vector<std::byte> out(size);
    std::memcpy(out.data(), png, size);
    std::free(png);
    return out;
}

Status write_png(const render::Image& image, const std::filesystem::path& path) {
    const std::string name = path.string();
    Result<std::vector<std::byte>> encoded = encode_png(image);
    if (!encoded) {
        return Error{name, 0, encoded.error().message};
    }
    return write_file_atomically(path, *encoded);
}

} // namespace orrery::stage
