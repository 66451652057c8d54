// The XML scene parser on arbitrary text in memory (scene::parse_scene), against a temporary
// folder holding the files the seeds name, so valid scenes get past the file checks. An accepted
// scene must evaluate to finite camera and world matrices with unit axes and directions; a
// rejected one must give clean, bounded errors.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <variant>

#include <glm/geometric.hpp>

#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>

#include "fuzz_checks.hpp"

namespace {

namespace fs = std::filesystem;

fs::path folder;

void remove_folder() {
    std::error_code ec;
    fs::remove_all(folder, ec);
}

bool unit(glm::vec3 v) {
    return std::abs(glm::length(v) - 1.0F) < 1e-3F;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    std::string name = (fs::temp_directory_path() / "orrery-fuzz-scene-XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) {
        std::perror("fuzz_scene: mkdtemp");
        std::abort();
    }
    folder = name;
    std::atexit(remove_folder);
    // The files the seeds name (the course's scenes, the demo, tests/fuzz/seeds/scene): existence
    // is all parse_scene checks.
    const char* const files[] = {
        "box.3d",          "plane_2_3.3d", "box_2_3.3d",  "sphere_1_10_10.3d", "sphere_1_8_8.3d",
        "cone_1_2_4_3.3d", "bezier_10.3d", "sphere.3d",   "comet.3d",          "ring.3d",
        "model.obj",       "sub/box.3d",   "texture.png", "earth.jpg",         "box.jpg",
        "cone.jpg",        "earth.png",    "moon.png",    "sun.png",           "saturn_ring.png",
        "comet.png",       "tex/wood.jpg",
    };
    for (const char* file : files) {
        fs::create_directories((folder / file).parent_path());
        std::ofstream(folder / file) << "orrery-3d 1\n";
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace scene = orrery::scene;
    using orrery::fuzz::require;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const fs::path source = folder / "fuzz.xml";
    const scene::LoadReport report = scene::parse_scene(text, source);
    require(report.scene.has_value() == report.errors.empty(), "scene set iff no errors");
    require(report.errors.size() <= scene::max_reported_errors + 1, "more errors than the cap");
    for (const orrery::Error& e : report.errors) {
        orrery::fuzz::check_error(e, source.string());
    }
    if (!report.scene) {
        return 0;
    }
    const scene::Scene& s = *report.scene;
    require(!s.nodes.empty() && s.nodes[0].parent == scene::no_parent, "no top-level group");
    for (const scene::Light& light : s.lights) {
        if (light.type != scene::LightType::Point) {
            require(unit(light.direction), "light direction not unit");
        }
    }
    for (const scene::TransformOp& op : s.ops) {
        if (const auto* r = std::get_if<scene::Rotate>(&op)) {
            require(unit(r->axis), "rotation axis not unit");
        } else if (const auto* t = std::get_if<scene::TimedRotate>(&op)) {
            require(unit(t->axis), "timed rotation axis not unit");
        }
    }
    for (const double t : {0.0, 1.75}) {
        const scene::Frame frame = scene::evaluate(s, t);
        require(orrery::fuzz::finite(frame.camera.view), "camera view not finite");
        require(orrery::fuzz::finite(frame.camera.projection), "camera projection not finite");
        // scene::max_world_coordinate bounds every group's matrix at every time.
        for (const glm::mat4& world : frame.node_world) {
            require(orrery::fuzz::finite(world), "a group's world matrix is not finite");
        }
    }
    return 0;
}
