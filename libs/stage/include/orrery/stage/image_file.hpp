#pragma once
// Image files at the edge of the library stack: textures are decoded here (the renderer takes
// decoded images only) and pictures are written here, atomically.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include <orrery/geometry/result.hpp>
#include <orrery/render/image.hpp>

namespace orrery::stage {

/// Largest width or height an image file may have to be decoded (render::max_texture_size).
inline constexpr int max_image_side = 16384;
/// Largest image file read (a 16384 x 16384 RGBA PNG stored without compression is 1 GiB).
inline constexpr std::uint64_t max_image_file_bytes = std::uint64_t{1} << 30;

/// Decodes an image held in memory (PNG, JPEG, BMP, TGA, GIF or 8-bit binary PNM, with
/// stb_image; its other formats, PSD, PIC and HDR, and 16-bit PNM are refused) into RGBA8, rows
/// top to bottom. `name` is the file the bytes came from, for messages. A truncated or malformed
/// image, or one larger than max_image_side a side, is an Error naming `name` and saying what is
/// wrong. A file too short for what its header declares (a PNG chunk past the end, missing PNM
/// pixels, a JPEG, BMP, TGA or GIF smaller than any valid file of its size) is caught before
/// stb_image allocates for it.
[[nodiscard]] Result<render::Image> decode_image(std::span<const std::byte> bytes,
                                                 std::string_view name);

/// Reads and decodes an image file, as decode_image(). A missing file, a folder or another
/// non-regular file (a FIFO is never opened for a blocking read), or a file larger than
/// max_image_file_bytes, is an Error naming the file.
[[nodiscard]] Result<render::Image> read_image(const std::filesystem::path& path);

/// PNG compression level of encode_png() and write_png(). Chosen by BM_encode_png
/// (docs/PERFORMANCE.md): unfiltered rows at zlib level 2 encode a demo frame at 720p about 4x
/// faster than libspng's defaults (adaptive filters, level 6) and 2x faster than level 6
/// unfiltered, for files about a fifth larger than the defaults'.
inline constexpr int default_png_level = 2;

/// `image` as the bytes of an 8-bit RGBA PNG file (libspng, no row filters), zlib `level` in
/// [0, 9]. Fails on an
/// empty image (the Error names no file).
[[nodiscard]] Result<std::vector<std::byte>> encode_png(const render::Image& image,
                                                        int level = default_png_level);

/// Writes `image` as a PNG (encode_png()). The file appears whole or not at all: it is written to a
/// temporary file in the same folder and renamed over `path`. Fails (naming `path`) on an empty
/// image, an unwritable folder or a full disk.
[[nodiscard]] Status write_png(const render::Image& image, const std::filesystem::path& path);

} // namespace orrery::stage
