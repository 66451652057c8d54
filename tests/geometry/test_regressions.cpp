// Every file under tests/data/regressions/{3d,obj,patch}/ (minimised fuzz crashes and hostile
// inputs) is read by its reader and rejected with a clean Error, without a crash.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <orrery/geometry/bezier.hpp>
#include <orrery/geometry/input_text.hpp>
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

TEST_CASE("regressions: every .3d, .obj and .patch input is rejected cleanly") {
    struct Reader {
        const char* folder;
        const char* extension;
    };
    for (const Reader reader : {Reader{"3d", ".3d"}, Reader{"obj", ".obj"}}) {
        const auto files = inputs(reader.folder, reader.extension);
        REQUIRE_FALSE(files.empty());
        for (const fs::path& path : files) {
            CAPTURE(path);
            const auto mesh = geo::read_model(path);
            REQUIRE_FALSE(mesh.ok());
            check_clean(mesh.error(), path);
        }
    }
    const auto files = inputs("patch", ".patch");
    REQUIRE_FALSE(files.empty());
    for (const fs::path& path : files) {
        CAPTURE(path);
        const auto set = geo::read_patches(path);
        REQUIRE_FALSE(set.ok());
        check_clean(set.error(), path);
    }
}
