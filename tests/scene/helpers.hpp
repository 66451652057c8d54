#pragma once
// Shared helpers of the scene tests: scratch folders with placeholder files, scene text builders.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace orrery::scene::test {

/// A fresh folder under the test output directory.
inline std::filesystem::path scratch_dir(std::string_view name) {
    const std::filesystem::path dir = std::filesystem::path(ORRERY_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_text(const std::filesystem::path& path, std::string_view text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << text;
}

/// A placeholder file: load_scene() only checks that referenced files exist.
inline void touch(const std::filesystem::path& path) {
    write_text(path, "");
}

/// A complete scene around `group_body` (the inside of the top-level <group>), with an optional
/// extra `world_extra` (e.g. <lights>) after the camera.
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

/// Where the object-space origin lands.
inline glm::vec3 origin_of(const glm::mat4& m) {
    return glm::vec3(m[3]);
}

} // namespace orrery::scene::test
