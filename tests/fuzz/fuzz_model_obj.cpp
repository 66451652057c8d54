// The OBJ reader on arbitrary bytes: a mesh that holds its invariants, or a clean Error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <orrery/geometry/model_file.hpp>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto mesh = orrery::geometry::parse_obj(text, "fuzz.obj");
    if (!mesh) {
        orrery::fuzz::check_error(mesh.error(), "fuzz.obj");
        return 0;
    }
    orrery::fuzz::check_mesh(*mesh);
    return 0;
}
