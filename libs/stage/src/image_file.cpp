#include <orrery/stage/image_file.hpp>

#include <spng.h>
#include <stb_image.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <orrery/geometry/input_text.hpp>

#include "atomic_file.hpp"

namespace orrery::stage {

namespace {

std::string stb_reason() {
    const char* reason = stbi_failure_reason();
    const std::string text = reason != nullptr ? reason : "unknown error";
    // stb_image copies input into some reasons (an unknown PNG chunk's four type bytes): escaped
    // like any input quoted in a message.
    return text == "outofmem" ? "out of memory" : geometry::printable(text, 80);
}

bool starts_with(std::span<const std::byte> bytes, std::string_view magic) {
    return bytes.size() >= magic.size() &&
           std::memcmp(bytes.data(), magic.data(), magic.size()) == 0;
}

// The big-endian 32-bit number at `at` (at + 4 <= bytes.size()).
std::uint32_t be32(std::span<const std::byte> bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        v = (v << 8) | std::to_integer<std::uint32_t>(bytes[at + k]);
    }
    return v;
}

constexpr std::string_view png_signature{"\x89PNG\r\n\x1a\n", 8};

// The size in a PNG's IHDR chunk, when `bytes` start with the PNG signature and an IHDR chunk.
// stb_image refuses a PNG of more than 2^30 bytes of pixels ("too large") in its header pass, and
// stbi_info() then tries every other format and reports the last one's "unknown image type"; the
// size read here names the real reason.
std::optional<std::pair<std::uint32_t, std::uint32_t>> png_size(std::span<const std::byte> bytes) {
    // The signature, then IHDR's length (13) and type, then its width and height.
    if (bytes.size() < 24 || !starts_with(bytes, png_signature) || be32(bytes, 8) != 13 ||
        !starts_with(bytes.subspan(12), "IHDR")) {
        return std::nullopt;
    }
    return std::pair{be32(bytes, 16), be32(bytes, 20)};
}

// A PNG's chunks, walked before stb_image sees them: each chunk's declared length, and its 4-byte
// CRC, must fit in the bytes that follow its header. stb_image grows its IDAT buffer to the
// declared length before it reads a byte of it (doubling, up to 2 GiB), so a 60-byte file
// declaring a 2 GiB IDAT chunk would allocate 2 GiB only to find the data missing; it does so
// whether or not the CRC is there (it never reads it), so the last chunk's header alone is
// enough. The walk stops at IEND; bytes after it are not read by anyone.
std::optional<std::string> png_chunk_error(std::span<const std::byte> bytes) {
    if (!starts_with(bytes, png_signature)) {
        return std::nullopt;
    }
    constexpr std::size_t header_size = 8; // length and type
    constexpr std::size_t crc_size = 4;
    std::size_t at = png_signature.size();
    while (at < bytes.size()) {
        const std::size_t left = bytes.size() - at;
        if (left < header_size) {
            return fmt::format("truncated PNG: the file ends {} bytes into a chunk header at "
                               "byte {} (before an IEND chunk)",
                               left, at);
        }
        const std::uint32_t length = be32(bytes, at);
        std::string type(4, ' ');
        for (std::size_t k = 0; k < 4; ++k) {
            type[k] = static_cast<char>(bytes[at + 4 + k]);
        }
        const std::size_t after_header = left - header_size;
        if (std::uint64_t{length} + crc_size > after_header) {
            return fmt::format("truncated PNG: the '{}' chunk at byte {} needs {} bytes of data "
                               "and a 4-byte CRC, and only {} bytes follow its header",
                               geometry::printable(type, 16), at, length, after_header);
        }
        if (type == "IEND") {
            break;
        }
        at += header_size + std::size_t{length} + crc_size;
    }
    return std::nullopt;
}

// The formats stb_image reads but Orrery does not: none is a texture format of OBJ/MTL or glTF,
// and stb_image's loaders for them are its least exercised. Each is recognised by the magic
// number stb_image's own test looks for, so with these refused stb_image never runs them.
std::optional<std::string_view> refused_format(std::span<const std::byte> bytes) {
    const auto starts = [&](std::string_view magic) { return starts_with(bytes, magic); };
    if (starts("8BPS")) {
        return "Photoshop (PSD)";
    }
    if (starts("\x53\x80\xf6\x34")) {
        return "Softimage PIC";
    }
    if (starts("#?RADIANCE\n") || starts("#?RGBE\n")) {
        return "Radiance HDR";
    }
    return std::nullopt;
}

// A binary PNM (P5 grey, P6 RGB), checked before stb_image decodes it: 8 bits a sample only, and
// every pixel present. fuzz_image found stb_image's PNM loader reading past its buffer on a 16-bit
// PGM whose pixels are missing. The header is read as stb_image reads it: whitespace and '#'
// comments between the magic number, the width, the height and the largest value.
std::optional<std::string> pnm_error(std::span<const std::byte> bytes) {
    if (!starts_with(bytes, "P5") && !starts_with(bytes, "P6")) {
        return std::nullopt;
    }
    const int channels = starts_with(bytes, "P5") ? 1 : 3;
    std::size_t at = 2;
    const auto skip = [&] {
        while (at < bytes.size()) {
            const char c = std::to_integer<char>(bytes[at]);
            if (c == '#') {
                while (at < bytes.size() && std::to_integer<char>(bytes[at]) != '\n') {
                    ++at;
                }
            } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
                ++at;
            } else {
                break;
            }
        }
    };
    bool too_long = false; // a number of more than 9 digits
    const auto number = [&]() -> std::optional<std::uint64_t> {
        skip();
        // Every digit is read, as stb_image reads them: stopping early would read the rest of a
        // long number as the next one, and the two readings of the header would disagree.
        std::uint64_t value = 0;
        const std::size_t first = at;
        while (at < bytes.size() && std::to_integer<char>(bytes[at]) >= '0' &&
               std::to_integer<char>(bytes[at]) <= '9') {
            if (at - first < 9) {
                value =
                    value * 10 + static_cast<std::uint64_t>(std::to_integer<char>(bytes[at]) - '0');
            }
            ++at;
        }
        if (at - first > 9) {
            too_long = true;
        }
        return at > first ? std::optional(value) : std::nullopt;
    };
    const auto width = number();
    const auto height = number();
    const auto max_value = number();
    if (too_long) {
        return std::string("malformed PNM header: a number of more than 9 digits");
    }
    if (!width || !height || !max_value || at >= bytes.size()) {
        return std::string("malformed PNM header (expected P5 or P6, the width, the height and "
                           "the largest sample value)");
    }
    if (*max_value > 255) {
        return fmt::format("the PNM image's largest sample value is {}: only 8-bit PNM images "
                           "(at most 255) are read",
                           *max_value);
    }
    ++at; // the one whitespace byte before the pixels
    const std::uint64_t needed = *width * *height * static_cast<std::uint64_t>(channels);
    if (needed > bytes.size() - at) {
        return fmt::format("truncated PNM: a {}x{} image needs {} bytes of pixels, and {} follow "
                           "its header",
                           *width, *height, needed, bytes.size() - at);
    }
    return std::nullopt;
}

std::uint32_t le16(std::span<const std::byte> bytes, std::size_t at) {
    return std::to_integer<std::uint32_t>(bytes[at]) |
           (std::to_integer<std::uint32_t>(bytes[at + 1]) << 8);
}

// A file too small for the pixels its header declares, for the formats whose decoders stb_image
// runs to the end of the declared size whatever the data: its JPEG, BMP, TGA and GIF loaders
// allocate the whole picture and, when the data runs out, go on decoding zeros. A 242-byte JPEG
// declaring 16384 x 16384 pixels took 9 s and 2 GiB that way. Each bound is one every valid file
// meets: uncompressed rows need their bytes; a JPEG codes the DC value of every 8x8 block of
// every component with a Huffman code of at least one bit, and whatever its sampling factors
// (1 to 4) its blocks cover the picture at least once per 256 pixels; a TGA run packet holds at
// most 128 pixels; an LZW code of a GIF stands for at most 4096 pixels of its screen (a GIF whose
// one small frame sits on a huge screen is refused too: stb_image fills the whole screen). (PNG
// needs no bound: stb_image inflates into a growing buffer and checks the row count before it
// allocates the picture; PNM is checked by pnm_error().) `width` and `height` are the header's, at
// most max_image_side.
std::optional<std::string> pixel_data_error(std::span<const std::byte> bytes, int width,
                                            int height) {
    const auto w = static_cast<std::uint64_t>(width);
    const auto h = static_cast<std::uint64_t>(height);
    const std::uint64_t size = bytes.size();
    const auto short_file = [&](std::string_view format, std::uint64_t needed,
                                std::string_view why) -> std::optional<std::string> {
        if (size >= needed) {
            return std::nullopt;
        }
        return fmt::format("truncated {}: a {}x{} image needs at least {} bytes ({}), and the "
                           "file has {}",
                           format, width, height, needed, why, size);
    };
    if (starts_with(bytes, "\xff\xd8")) {
        return short_file("JPEG", ((w * h + 255) / 256 + 7) / 8, "a bit for each 256 pixels");
    }
    if (starts_with(bytes, "GIF8")) {
        return short_file("GIF", (w * h + 4095) / 4096 * 12 / 8, "12 bits for each 4096 pixels");
    }
    if (starts_with(bytes, "BM") && bytes.size() >= 30) {
        // BITMAPCOREHEADER (12 bytes) has the bits per pixel at byte 24, the later headers at 28.
        const std::uint32_t info_size =
            static_cast<std::uint32_t>(le16(bytes, 14)) | (le16(bytes, 16) << 16);
        const std::uint32_t bits = le16(bytes, info_size == 12 ? 24 : 28);
        return short_file("BMP", (w * bits + 31) / 32 * 4 * h, "rows of 4-byte-aligned pixels");
    }
    if (starts_with(bytes, png_signature) || starts_with(bytes, "P5") || starts_with(bytes, "P6") ||
        bytes.size() < 18) {
        return std::nullopt;
    }
    // What is left is TGA (stb_image recognises it last, by its header's values).
    const auto type = std::to_integer<std::uint32_t>(bytes[2]);
    const std::uint64_t pixel_bytes = (std::to_integer<std::uint64_t>(bytes[16]) + 7) / 8;
    if (type == 1 || type == 2 || type == 3) {
        return short_file("TGA", w * h * pixel_bytes, "uncompressed pixels");
    }
    if (type == 9 || type == 10 || type == 11) {
        return short_file("TGA", (w * h + 127) / 128 * (1 + pixel_bytes),
                          "a run packet for each 128 pixels");
    }
    return std::nullopt;
}

Error too_large(const std::string& file, std::uint64_t width, std::uint64_t height) {
    return Error{file, 0,
                 fmt::format("image is {}x{}; at most {} pixels a side are supported", width,
                             height, max_image_side)};
}

} // namespace

Result<render::Image> decode_image(std::span<const std::byte> bytes, std::string_view name) {
    const std::string file(name);
    if (bytes.empty()) {
        return Error{file, 0, "not a readable image: the file is empty"};
    }
    if (bytes.size() > max_image_file_bytes) {
        return Error{file, 0,
                     fmt::format("the image file is {}, more than the {} an image may have",
                                 geometry::byte_size_text(bytes.size()),
                                 geometry::byte_size_text(max_image_file_bytes))};
    }
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int length = static_cast<int>(bytes.size());
    int width = 0;
    int height = 0;
    int channels = 0;
    // The header first: a size too large to decode is named as such, before any allocation.
    if (const auto png = png_size(bytes);
        png && (png->first > static_cast<std::uint32_t>(max_image_side) ||
                png->second > static_cast<std::uint32_t>(max_image_side))) {
        return too_large(file, png->first, png->second);
    }
    if (const auto format = refused_format(bytes)) {
        return Error{file, 0,
                     fmt::format("{} images are not read (textures may be PNG, JPEG, BMP, TGA, "
                                 "GIF or 8-bit PNM)",
                                 *format)};
    }
    if (const auto pnm = pnm_error(bytes)) {
        return Error{file, 0, *pnm};
    }
    if (const auto chunk_error = png_chunk_error(bytes)) {
        return Error{file, 0, *chunk_error};
    }
    if (stbi_info_from_memory(data, length, &width, &height, &channels) == 0) {
        return Error{file, 0, fmt::format("not a readable image: {}", stb_reason())};
    }
    if (width < 1 || height < 1 || width > max_image_side || height > max_image_side) {
        return too_large(file, static_cast<std::uint64_t>(std::max(width, 0)),
                         static_cast<std::uint64_t>(std::max(height, 0)));
    }
    if (const auto data_error = pixel_data_error(bytes, width, height)) {
        return Error{file, 0, *data_error};
    }
    const auto memory_error = [&] {
        return Error{file, 0,
                     fmt::format("out of memory decoding the {}x{} image (it needs {})", width,
                                 height,
                                 geometry::byte_size_text(static_cast<std::uint64_t>(width) *
                                                          static_cast<std::uint64_t>(height) * 8))};
    };
    stbi_uc* pixels = stbi_load_from_memory(data, length, &width, &height, &channels, 4);
    if (pixels == nullptr) {
        const char* reason = stbi_failure_reason();
        if (reason != nullptr && std::string_view(reason) == "outofmem") {
            return memory_error();
        }
        return Error{file, 0, fmt::format("cannot decode image: {}", stb_reason())};
    }
    try {
        render::Image image(width, height);
        std::memcpy(image.rgba.data(), pixels, image.rgba.size());
        stbi_image_free(pixels);
        return image;
    } catch (const std::bad_alloc&) {
        stbi_image_free(pixels);
        return memory_error();
    }
}

Result<render::Image> read_image(const std::filesystem::path& path) {
    // Regular files only, bounded, read without blocking: the rules of every reader.
    std::string bytes;
    if (Status read = geometry::read_text_file(path, bytes, max_image_file_bytes); !read) {
        return Error{path.string(), 0, "cannot read image: " + read.error().message};
    }
    return decode_image(std::as_bytes(std::span(bytes)), path.string());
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
