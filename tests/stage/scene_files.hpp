#pragma once
// Scene files for the stage tests: a scene text with the models it names, in a scratch folder
// (tests/support's files.hpp).

#include <filesystem>
#include <string>
#include <string_view>

#include <doctest/doctest.h>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>
#include <orrery/testing/files.hpp>

namespace orrery::stage::testing {

using orrery::testing::scratch_dir;
using orrery::testing::write_text;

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
