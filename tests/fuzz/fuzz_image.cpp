// Texture decoding (stage::decode_image(), PNG, JPEG and the other formats stb_image reads) on
// arbitrary bytes: an image of the size its header gives, within the renderer's limits, or a
// clean Error.
#include <cstddef>
#include <cstdint>
#include <span>

#include <stb_image.h>

#include <orrery/stage/image_file.hpp>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace stage = orrery::stage;
    // A header may ask for up to 16384 x 16384 pixels (1 GiB decoded), which is legal: decoding
    // those takes seconds and most of libFuzzer's memory limit and finds nothing new, so inputs
    // claiming more than 4 Mpixels are only decoded when the size is refused anyway.
    int w = 0;
    int h = 0;
    int channels = 0;
    if (size <= static_cast<std::size_t>(INT32_MAX) &&
        stbi_info_from_memory(data, static_cast<int>(size), &w, &h, &channels) != 0 &&
        static_cast<std::int64_t>(w) * h > (std::int64_t{1} << 22) && w <= stage::max_image_side &&
        h <= stage::max_image_side) {
        return 0;
    }
    const auto image = stage::decode_image(std::as_bytes(std::span(data, size)), "fuzz.png");
    if (!image) {
        orrery::fuzz::check_error(image.error(), "fuzz.png");
        return 0;
    }
    orrery::fuzz::require(image->width >= 1 && image->height >= 1 &&
                              image->width <= stage::max_image_side &&
                              image->height <= stage::max_image_side,
                          "accepted an image of a size the renderer refuses");
    orrery::fuzz::require(image->rgba.size() == static_cast<std::size_t>(image->width) *
                                                    static_cast<std::size_t>(image->height) * 4,
                          "the pixels do not match the size");
    return 0;
}
