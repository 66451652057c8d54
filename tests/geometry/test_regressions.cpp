// Every file under tests/data/regressions/{3d,obj,patch,glb}/ (minimised fuzz crashes and hostile
// inputs) is read by its reader and rejected with a clean Error, without a crash.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <orrery/geometry/bezier.hpp>
#include <orrery/geometry/input_text.hpp>
#include <orrery/geometry/model.hpp>
#include <orrery/geometry/model_file.hpp>

namespace geo = orrery::geometry;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs(const char* reader, const char* extension) {
    const fs::path dir = fs::path(ORRERY_SOURCE_DIR) / "tests" / "data" / "regressions" / reader;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.is_regular_file() && entry.path().extension() == extension) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

void check_clean(const orrery::Error& e, const fs::path& path) {
    INFO(e.describe());
    CHECK(e.file == path.string());
    CHECK(e.line >= 0);
    CHECK_FALSE(e.message.empty());
    CHECK(e.message.size() < 2000);
    CHECK(geo::printable(e.message, e.message.size()) == e.message);
}

} // namespace

TEST_CASE("regressions: every .3d, .obj, .patch and .glb input is rejected cleanly") {
    const auto reject_all = [](const char* folder, const char* extension, auto read) {
        const auto files = inputs(folder, extension);
        REQUIRE_FALSE(files.empty());
        for (const fs::path& path : files) {
            CAPTURE(path);
            const auto result = read(path);
            REQUIRE_FALSE(result.ok());
            check_clean(result.error(), path);
        }
    };
    reject_all("3d", ".3d", [](const fs::path& p) { return geo::read_model(p); });
    reject_all("obj", ".obj", [](const fs::path& p) { return geo::read_model(p); });
    reject_all("patch", ".patch", [](const fs::path& p) { return geo::read_patches(p); });
    // Both glTF readers: the direct one (declining hands the file to tinygltf) and tinygltf's.
    reject_all("glb", ".glb", [](const fs::path& p) { return geo::read_gltf(p); });
    reject_all("glb", ".glb", [](const fs::path& p) {
        geo::ModelData model;
        return geo::read_gltf_into(p, model, geo::GltfReader::Tinygltf);
    });
}
