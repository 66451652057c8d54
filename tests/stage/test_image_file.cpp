// Image files at the edge: decoding (PNG and JPEG as other tools write them: the course's
// textures, made by Photoshop and web tools), the refusals, and the atomic PNG writer.
#include <orrery/stage/image_file.hpp>

#include <orrery/geometry/input_text.hpp>

#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include <sys/stat.h>

namespace fs = std::filesystem;
using orrery::render::Image;
using namespace orrery::stage;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(ORRERY_TEST_OUTPUT_DIR) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<std::byte> bytes_of(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> chars{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
    std::vector<std::byte> out(chars.size());
    std::memcpy(out.data(), chars.data(), chars.size());
    return out;
}

Image gradient(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            image.set(x, y,
                      {static_cast<std::uint8_t>(40 * x), static_cast<std::uint8_t>(80 * y), 7,
                       static_cast<std::uint8_t>(255 - x)});
        }
    }
    return image;
}

// The message read_image() refuses tests/data/regressions/image/`name` with (the test stops if
// the file is read).
std::string regression_error(std::string_view name) {
    const auto image =
        read_image(fs::path(ORRERY_SOURCE_DIR) / "tests/data/regressions/image" / name);
    REQUIRE_FALSE(image.ok());
    return image.error().message;
}

} // namespace

TEST_CASE("PNG write and read round-trip exactly, and leave no temporary file") {
    const fs::path dir = scratch("roundtrip");
    const Image image = gradient(5, 3);
    const auto written = write_png(image, dir / "roundtrip.png");
    REQUIRE_MESSAGE(written.ok(), written.error().describe());
    const auto back = read_image(dir / "roundtrip.png");
    REQUIRE_MESSAGE(back.ok(), back.error().describe());
    CHECK(*back == image);
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        (void)entry;
        ++files;
    }
    CHECK(files == 1);
    // The usual permissions, not the temporary file's 0600.
    struct stat info {};
    REQUIRE(::stat((dir / "roundtrip.png").c_str(), &info) == 0);
    CHECK((info.st_mode & 0044) == 0044);
}

TEST_CASE("a PNG name of NAME_MAX characters is written (the temporary name is short)") {
    const fs::path dir = scratch("long_name");
    const std::string name = std::string(251, 'a') + ".png"; // 255 characters
    const auto written = write_png(gradient(2, 2), dir / name);
    REQUIRE_MESSAGE(written.ok(), written.error().describe());
    CHECK(fs::is_regular_file(dir / name));
}

TEST_CASE("writing a PNG into a missing folder is an error naming the file and the reason") {
    const auto status = write_png(Image(2, 2), "/nonexistent-folder/x.png");
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().file == "/nonexistent-folder/x.png");
    CHECK(status.error().message ==
          "cannot write: the folder '/nonexistent-folder' does not exist");
}

TEST_CASE("write_png replaces a regular file but refuses a FIFO, a folder or a device") {
    const fs::path dir = scratch("special_targets");
    std::ofstream(dir / "old.png") << "old contents";
    REQUIRE(write_png(gradient(2, 2), dir / "old.png").ok());
    CHECK(read_image(dir / "old.png").ok());
    REQUIRE(::mkfifo((dir / "fifo.png").c_str(), 0600) == 0);
    fs::create_directory(dir / "folder.png");
    for (const fs::path& target : {dir / "fifo.png", dir / "folder.png", fs::path("/dev/null")}) {
        CAPTURE(target.string());
        const auto status = write_png(gradient(2, 2), target);
        REQUIRE_FALSE(status.ok());
        CHECK(status.error().message == "cannot write: it exists and is not a regular file");
    }
    CHECK(fs::is_fifo(dir / "fifo.png"));
    CHECK(fs::is_directory(dir / "folder.png"));
}

TEST_CASE("reading a file that is not an image, or is missing, or is a folder, names the file") {
    const auto text = read_image(ORRERY_SOURCE_DIR "/CMakeLists.txt");
    REQUIRE_FALSE(text.ok());
    CHECK(text.error().describe().find("CMakeLists.txt: not a readable image") !=
          std::string::npos);
    const auto missing = read_image("/nonexistent/missing.jpg");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().describe() ==
          "/nonexistent/missing.jpg: cannot read image: cannot open: No such file or directory");
    const auto folder = read_image(ORRERY_SOURCE_DIR);
    REQUIRE_FALSE(folder.ok());
    CHECK(folder.error().message == "cannot read image: is a directory, not a file");
}

TEST_CASE("an empty image file, and one over the size limit, are refused naming the file") {
    const fs::path dir = scratch("empty_and_huge");
    std::ofstream(dir / "empty.png").close();
    const auto empty = read_image(dir / "empty.png");
    REQUIRE_FALSE(empty.ok());
    CHECK(empty.error().file == (dir / "empty.png").string());
    CHECK(empty.error().message == "not a readable image: the file is empty");
    // A sparse file one byte over max_image_file_bytes: refused by its size, never read.
    const fs::path huge = dir / "huge.png";
    std::ofstream(huge).close();
    fs::resize_file(huge, max_image_file_bytes + 1);
    const auto over = read_image(huge);
    REQUIRE_FALSE(over.ok());
    CHECK(over.error().file == huge.string());
    CHECK(over.error().message.starts_with("cannot read image: the file is "));
    CHECK(over.error().message.ends_with(", more than the 1 GiB limit for this kind of file"));
    fs::remove(huge);
}

TEST_CASE("a truncated PNG is refused, not decoded into a partial picture") {
    const fs::path dir = scratch("truncated");
    REQUIRE(write_png(gradient(64, 64), dir / "whole.png").ok());
    std::vector<std::byte> bytes = bytes_of(dir / "whole.png");
    REQUIRE(bytes.size() > 100);
    for (const std::size_t keep : {bytes.size() / 2, std::size_t(40), std::size_t(8)}) {
        CAPTURE(keep);
        const auto decoded = decode_image(std::span(bytes).first(keep), "cut.png");
        REQUIRE_FALSE(decoded.ok());
        CHECK(decoded.error().file == "cut.png");
    }
    CHECK(decode_image(bytes, "whole.png").ok());
}

TEST_CASE("an image larger than the renderer takes is named as such before it is decoded") {
    // A valid PNG signature and IHDR chunk for 20000 x 10 pixels, and nothing else: the header
    // alone says the size.
    const unsigned char header[] = {0x89, 'P',  'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0,    0, 0,
                                    0x0d, 'I',  'H', 'D', 'R',  0,    0,    0x4e, 0x20, 0, 0,
                                    0,    0x0a, 8,   6,   0,    0,    0,    0,    0,    0, 0};
    const auto decoded = decode_image(std::as_bytes(std::span(header)), "huge.png");
    REQUIRE_FALSE(decoded.ok());
    CHECK(decoded.error().message ==
          "image is 20000x10; at most 16384 pixels a side are supported");
}

TEST_CASE("the course's textures, JPEGs written by other tools, decode to their sizes") {
    const fs::path dir = fs::path(ORRERY_CONFORMANCE_DIR) / "phase4";
    if (!fs::is_directory(dir)) {
        MESSAGE("skipped: the course's data is not at " << dir.string());
        return;
    }
    // relva.jpg: Photoshop Elements, EXIF; teapot.jpg: EXIF little-endian; earth.jpg: 2:1 map.
    const struct {
        const char* file;
        int width, height;
    } cases[] = {{"relva.jpg", 512, 512},
                 {"teapot.jpg", 1300, 1300},
                 {"earth.jpg", 2000, 1000},
                 {"box.jpg", 225, 225}};
    for (const auto& c : cases) {
        CAPTURE(c.file);
        const auto image = read_image(dir / c.file);
        REQUIRE_MESSAGE(image.ok(), image.error().describe());
        CHECK(image->width == c.width);
        CHECK(image->height == c.height);
        // Opaque, and not one flat colour.
        CHECK(image->at(0, 0).a == 255);
        CHECK_FALSE(image->at(0, 0) == image->at(c.width / 2, c.height / 2));
    }
}

TEST_CASE("regressions: every image under tests/data/regressions/image/ is refused cleanly") {
    const fs::path dir = fs::path(ORRERY_SOURCE_DIR) / "tests" / "data" / "regressions" / "image";
    int count = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        CAPTURE(entry.path().string());
        const auto image = read_image(entry.path());
        REQUIRE_FALSE(image.ok());
        CHECK(image.error().file == entry.path().string());
        CHECK_FALSE(image.error().message.empty());
        CHECK(image.error().message.size() < 300);
        // Printable: stb_image puts input bytes into some of its reasons.
        CHECK(orrery::geometry::printable(image.error().message, 1000) == image.error().message);
        ++count;
    }
    CHECK(count >= 3);
}

TEST_CASE("a PNG header too large for stb_image's own check is named by its size") {
    CHECK(regression_error("100000x100000_header.png") ==
          "image is 100000x100000; at most 16384 pixels a side are supported");
}

TEST_CASE("a PNG chunk declaring more bytes than follow it is refused before stb_image sees it") {
    // Found by fuzz_image: a second IDAT chunk declaring 2 GiB made stb_image allocate 2 GiB
    // before reading it. The walk names the chunk, where it starts and what is missing.
    CHECK(regression_error("idat_declares_2gib.png") ==
          "truncated PNG: the 'IDAT' chunk at byte 53 needs 2147479552 bytes of data and a "
          "4-byte CRC, and only 5 bytes follow its header");
}

TEST_CASE("a PNG ending in a chunk header alone is walked too") {
    // Found by fuzz_image in CI after the walk above: the file ends with the 8-byte header of an
    // IDAT chunk declaring 2 GiB and no CRC after it. The first walk stopped where fewer than
    // 12 bytes remained, and stb_image, which never reads the CRC, allocated the 2 GiB.
    CHECK(regression_error("idat_header_only_declares_2gib.png") ==
          "truncated PNG: the 'IDAT' chunk at byte 53 needs 2147479552 bytes of data and a "
          "4-byte CRC, and only 0 bytes follow its header");
}

TEST_CASE("a PNG cut inside a chunk header is named as such") {
    auto png = encode_png(Image(2, 2));
    REQUIRE(png.ok());
    // Keep the signature, IHDR (25 bytes) and 5 bytes of the next chunk's header.
    png->resize(8 + 25 + 5);
    const auto image = decode_image(*png, "cut.png");
    REQUIRE_FALSE(image.ok());
    CHECK(image.error().message == "truncated PNG: the file ends 5 bytes into a chunk header at "
                                   "byte 33 (before an IEND chunk)");
}

TEST_CASE("bytes after a PNG's IEND chunk are not walked") {
    // Tools append data after IEND (some image hosts, steganography kits); stb_image ignores it,
    // and so must the chunk walk: these bytes would read as a chunk declaring ~4 GiB.
    const Image source = [] {
        Image im(3, 2);
        for (int y = 0; y < 2; ++y) {
            for (int x = 0; x < 3; ++x) {
                im.set(
                    x, y,
                    {static_cast<std::uint8_t>(40 * x), static_cast<std::uint8_t>(90 * y), 7, 255});
            }
        }
        return im;
    }();
    auto png = encode_png(source);
    REQUIRE(png.ok());
    for (int k = 0; k < 16; ++k) {
        png->push_back(std::byte{0xff});
    }
    const auto image = decode_image(*png, "trailing.png");
    REQUIRE_MESSAGE(image.ok(), image.error().describe());
    CHECK(image->rgba == source.rgba);
}

TEST_CASE("PSD, PIC and HDR images are refused by name, before stb_image decodes them") {
    using namespace std::string_view_literals;
    const struct {
        std::string_view bytes;
        const char* format;
    } cases[] = {{"8BPS\x00\x01"sv, "Photoshop (PSD)"},
                 {"\x53\x80\xf6\x34PICT"sv, "Softimage PIC"},
                 {"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n"sv, "Radiance HDR"},
                 {"#?RGBE\n"sv, "Radiance HDR"}};
    for (const auto& c : cases) {
        CAPTURE(c.format);
        const auto image = decode_image(std::as_bytes(std::span(c.bytes)), "t.img");
        REQUIRE_FALSE(image.ok());
        CHECK(image.error().message ==
              std::string(c.format) +
                  " images are not read (textures may be PNG, JPEG, BMP, TGA, GIF or 8-bit PNM)");
    }
}

TEST_CASE("8-bit PNM images decode, 16-bit, truncated and malformed ones are refused first") {
    using namespace std::string_view_literals;
    // As netpbm's tools write them (a comment after the magic number, as pnmtools and GIMP add).
    const auto ppm =
        "P6\n# CREATOR: GIMP PNM Filter Version 1.1\n2 1\n255\n\xff\x00\x00\x00\x80\xff"sv;
    const auto rgb = decode_image(std::as_bytes(std::span(ppm)), "t.ppm");
    REQUIRE_MESSAGE(rgb.ok(), rgb.error().describe());
    CHECK(rgb->width == 2);
    CHECK(rgb->at(0, 0) == Image::Pixel{255, 0, 0, 255});
    CHECK(rgb->at(1, 0) == Image::Pixel{0, 128, 255, 255});
    const auto pgm = "P5 2 2 255\n\x01\x02\x03\x04"sv;
    const auto grey = decode_image(std::as_bytes(std::span(pgm)), "t.pgm");
    REQUIRE_MESSAGE(grey.ok(), grey.error().describe());
    CHECK(grey->at(1, 1) == Image::Pixel{4, 4, 4, 255});

    const struct {
        std::string_view bytes;
        const char* message;
    } cases[] = {
        {"P5 2 2 65535\n\x01\x02\x03\x04\x05\x06\x07\x08"sv,
         "the PNM image's largest sample value is 65535: only 8-bit PNM images (at most 255) are "
         "read"},
        {"P6 2 2 255\n\x01\x02\x03"sv,
         "truncated PNM: a 2x2 image needs 12 bytes of pixels, and 3 follow its header"},
        {"P6 2 x"sv, "malformed PNM header (expected P5 or P6, the width, the height and the "
                     "largest sample value)"}};
    for (const auto& c : cases) {
        CAPTURE(c.message);
        const auto image = decode_image(std::as_bytes(std::span(c.bytes)), "t.pnm");
        REQUIRE_FALSE(image.ok());
        CHECK(image.error().message == c.message);
    }
    // Found by fuzz_image: stb_image's PNM loader read past its buffer on this 16-bit PGM whose
    // pixels are missing (it ends right after its largest value, 249999).
    CHECK(regression_error("pgm_16bit_no_pixels.pgm").starts_with("malformed PNM header"));
    // Found by fuzz_image from an empty corpus: a width of 117 digits. The header check read nine
    // of them and took the rest for the height, while stb_image read them all (and overflowed),
    // so the check passed a header stb_image then read past its buffer for.
    CHECK(regression_error("pgm_width_of_117_digits.pgm") ==
          "malformed PNM header: a number of more than 9 digits");
}

TEST_CASE("a JPEG, BMP, TGA or GIF too small for the size its header declares is refused "
          "before it is decoded") {
    // stb_image's loaders for these formats allocate the whole declared picture and decode
    // zeros once the data runs out: a 242-byte JPEG declaring 16384 x 16384 pixels took 9 s and
    // 2 GiB. Each header below declares 16384 x 16384; the bound each message gives is one every
    // valid file of that size meets (image_file.cpp, pixel_data_error()).
    using namespace std::string_view_literals;
    const auto le16 = [](std::string& s, unsigned v) {
        s += static_cast<char>(v & 0xff);
        s += static_cast<char>(v >> 8);
    };
    const auto le32 = [&](std::string& s, unsigned v) {
        le16(s, v & 0xffff);
        le16(s, v >> 16);
    };
    std::string bmp = "BM";
    le32(bmp, 54);
    le32(bmp, 0);
    le32(bmp, 54);
    le32(bmp, 40); // BITMAPINFOHEADER
    le32(bmp, 16384);
    le32(bmp, 16384);
    le16(bmp, 1);
    le16(bmp, 24); // bits per pixel
    for (int k = 0; k < 6; ++k) {
        le32(bmp, 0);
    }
    std::string tga("\0\0\x02\0\0\0\0\0\0\0\0\0"sv); // uncompressed true colour
    le16(tga, 16384);
    le16(tga, 16384);
    tga += "\x18\x20"sv; // 24 bits, top-left origin
    std::string rle_tga = tga;
    rle_tga[2] = 10; // run-length true colour
    std::string gif = "GIF89a";
    le16(gif, 16384);
    le16(gif, 16384);
    gif += "\0\0\0"sv;
    // A baseline JPEG's start (SOI, a quantisation table, SOF0 of 16384 x 16384, 3 components).
    std::string jpeg("\xff\xd8\xff\xdb\x00\x43\x00"sv);
    jpeg += std::string(64, '\x01');
    jpeg += "\xff\xc0\x00\x11\x08\x40\x00\x40\x00\x03\x01\x22\x00\x02\x11\x00\x03\x11\x00"sv;
    const struct {
        std::string bytes;
        std::string message;
    } cases[] = {
        {bmp, "truncated BMP: a 16384x16384 image needs at least 805306368 bytes (rows of "
              "4-byte-aligned pixels), and the file has 54"},
        {tga, "truncated TGA: a 16384x16384 image needs at least 805306368 bytes (uncompressed "
              "pixels), and the file has 18"},
        {rle_tga, "truncated TGA: a 16384x16384 image needs at least 8388608 bytes (a run packet "
                  "for each 128 pixels), and the file has 18"},
        {gif, "truncated GIF: a 16384x16384 image needs at least 98304 bytes (12 bits for each "
              "4096 pixels), and the file has 13"},
        {jpeg, "truncated JPEG: a 16384x16384 image needs at least 131072 bytes (a bit for each "
               "256 pixels), and the file has 90"}};
    for (const auto& c : cases) {
        CAPTURE(c.message);
        const auto image = decode_image(std::as_bytes(std::span(c.bytes)), "big");
        REQUIRE_FALSE(image.ok());
        CHECK(image.error().message == c.message);
    }
}
