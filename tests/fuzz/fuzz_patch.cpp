// The .patch reader on arbitrary bytes: a patch set whose indices are in range and which
// tessellates to a valid, finite mesh, or a clean Error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <orrery/geometry/bezier.hpp>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace geo = orrery::geometry;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto set = geo::parse_patches(text, "fuzz.patch");
    if (!set) {
        orrery::fuzz::check_error(set.error(), "fuzz.patch");
        return 0;
    }
    orrery::fuzz::require(!set->patches.empty(), "accepted a patch set without patches");
    for (const auto& patch : set->patches) {
        for (const std::uint32_t index : patch) {
            orrery::fuzz::require(index < set->points.size(), "accepted an index out of range");
        }
    }
    const geo::MeshData mesh = geo::tessellate(*set, 2, geo::Tangents::Yes);
    orrery::fuzz::check_mesh(mesh);
    return 0;
}
