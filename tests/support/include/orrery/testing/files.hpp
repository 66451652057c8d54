#pragma once
// Scratch files for tests: fresh folders under the test's output folder, text files, placeholder
// files, and the text of a small course scene.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

namespace orrery::testing {

/// A fresh, empty folder `name` under the test executable's output folder.
inline std::filesystem::path scratch_dir(std::string_view name) {
    const std::filesystem::path dir = std::filesystem::path(ORRERY_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// Writes `text` to `path` (binary, so line endings stay as given), making its folder.
inline void write_text(const std::filesystem::path& path, std::string_view text) {
    if (path.has_parent_path()) {
        std::filesystem::create_directories(path.parent_path());
    }
    std::ofstream out(path, std::ios::binary);
    out << text;
}

/// The whole file, or "" when it cannot be read.
inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// An empty placeholder file (the scene loader only checks that referenced files exist).
inline void touch(const std::filesystem::path& path) {
    write_text(path, "");
}

/// A complete course scene around `group_body` (the inside of the top-level <group>): a 512 x 512
/// window, a camera at (5, 5, 5) looking at the origin, and `world_extra` (e.g. <lights>) after
/// the camera.
inline std::string scene_text(std::string_view group_body, std::string_view world_extra = "") {
    std::string s = "<world>\n"
                    "  <window width=\"512\" height=\"512\"/>\n"
                    "  <camera>\n"
                    "    <position x=\"5\" y=\"5\" z=\"5\"/>\n"
                    "    <lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"
                    "  </camera>\n";
    s += world_extra;
    s += "  <group>\n";
    s += group_body;
    s += "  </group>\n</world>\n";
    return s;
}

} // namespace orrery::testing
