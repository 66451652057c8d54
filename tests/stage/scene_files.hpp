#pragma once
// Scene files for the stage tests: a scratch folder with a scene text and the models it names.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <doctest/doctest.h>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

namespace orrery::stage::testing {

/// A fresh folder under the test's output folder.
inline std::filesystem::path scratch_dir(std::string_view name) {
    const std::filesystem::path dir = std::filesystem::path(ORRERY_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_text(const std::filesystem::path& path, std::string_view text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

/// `folder`/plane.3d (side 2 in XZ, facing +Y) and `folder`/sphere.3d (radius 1).
inline void write_models(const std::filesystem::path& folder) {
    REQUIRE(geometry::write_model(geometry::plane(2.0f, 1), folder / "plane.3d").ok());
    REQUIRE(geometry::write_model(geometry::sphere(1.0f, 24, 12), folder / "sphere.3d").ok());
}

/// A scene text: a camera at (0, 5, 0.001) looking down at the origin with a 90 degree field of
/// view, `lights` inside <lights> (none: no <lights> element, an unlit scene), and `models`
/// inside the top group's <models>.
inline std::string scene_text(std::string_view models, std::string_view lights = "", int width = 64,
                              int height = 64) {
    std::string s = "<world>\n  <window width=\"" + std::to_string(width) + "\" height=\"" +
                    std::to_string(height) +
                    "\"/>\n"
                    "  <camera>\n"
                    "    <position x=\"0\" y=\"5\" z=\"0.001\"/>\n"
                    "    <lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"
                    "    <up x=\"0\" y=\"1\" z=\"0\"/>\n"
                    "    <projection fov=\"90\" near=\"1\" far=\"100\"/>\n"
                    "  </camera>\n";
    if (!lights.empty()) {
        s += "  <lights>\n";
        s += lights;
        s += "  </lights>\n";
    }
    s += "  <group>\n    <models>\n";
    s += models;
    s += "    </models>\n  </group>\n</world>\n";
    return s;
}

} // namespace orrery::stage::testing
