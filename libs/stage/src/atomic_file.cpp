#include "atomic_file.hpp"

#include <string_view>

#include <orrery/geometry/input_text.hpp>

namespace orrery::stage {

Status write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes) {
    // One writer for every output of the programs (models and pictures), in geometry.
    return geometry::write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

} // namespace orrery::stage
