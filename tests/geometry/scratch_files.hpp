#pragma once
// File helpers shared by the geometry tests that write and read model files.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace orrery::test {

/// An empty folder ORRERY_TEST_OUTPUT_DIR/<group>/<name>, made afresh for each call.
inline std::filesystem::path scratch(const std::string& group, const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(ORRERY_TEST_OUTPUT_DIR) / group / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// The bytes of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Writes `bytes` to `p`, replacing it.
inline void write_file(const std::filesystem::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

} // namespace orrery::test
