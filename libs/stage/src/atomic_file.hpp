#pragma once
// Writing a file so that it appears whole or not at all.

#include <cstddef>
#include <filesystem>
#include <span>

#include <orrery/geometry/result.hpp>

namespace orrery::stage {

/// geometry::write_file_atomically() for bytes: writes `bytes` to a temporary file in the folder of
/// `path` (a short name, so a valid `path` of up to NAME_MAX characters stays valid) and renames it
/// over `path`. Refuses to replace anything but a regular file (a FIFO, a device, a folder). On
/// failure nothing is left behind and the Error names `path` and the reason of the step that
/// failed.
[[nodiscard]] Status write_file_atomically(const std::filesystem::path& path,
                                           std::span<const std::byte> bytes);

} // namespace orrery::stage
