// The .3d reader on arbitrary bytes: a mesh that holds its invariants and writes back to itself
// exactly, or a clean Error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <orrery/geometry/model_file.hpp>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace geo = orrery::geometry;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto mesh = geo::parse_3d(text, "fuzz.3d");
    if (!mesh) {
        orrery::fuzz::check_error(mesh.error(), "fuzz.3d");
        return 0;
    }
    orrery::fuzz::check_mesh(*mesh);
    const auto again = geo::parse_3d(geo::format_3d(*mesh), "again.3d");
    orrery::fuzz::require(again.ok() && *again == *mesh, "format_3d does not read back");
    return 0;
}
