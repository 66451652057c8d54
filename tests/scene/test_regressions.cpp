// Every file under tests/data/regressions/scene/ (minimised fuzz crashes and hostile inputs) is
// parsed and rejected with clean errors, without a crash.
#include <orrery/geometry/input_text.hpp>
#include <orrery/scene/scene.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "helpers.hpp"

namespace fs = std::filesystem;

TEST_CASE("regressions: every scene input is rejected cleanly") {
    const fs::path dir = fs::path(ORRERY_SOURCE_DIR) / "tests" / "data" / "regressions" / "scene";
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.is_regular_file() && entry.path().extension() == ".xml") {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    REQUIRE_FALSE(files.empty());
    // The files they name exist, so each is rejected for what it is about.
    const fs::path folder = orrery::scene::test::scratch_dir("regressions");
    orrery::scene::test::touch(folder / "box.3d");
    for (const fs::path& path : files) {
        CAPTURE(path);
        std::ifstream in(path, std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        const fs::path source = folder / path.filename();
        const orrery::scene::LoadReport report = orrery::scene::parse_scene(text, source);
        REQUIRE_FALSE(report.ok());
        CHECK_FALSE(report.scene.has_value());
        CHECK(report.errors.size() <= orrery::scene::max_reported_errors + 1);
        for (const orrery::Error& e : report.errors) {
            INFO(e.describe());
            CHECK(e.file == source.string());
            CHECK(e.line >= 0);
            CHECK_FALSE(e.message.empty());
            CHECK(e.message.size() < 2000);
            CHECK(orrery::geometry::printable(e.message, e.message.size()) == e.message);
        }
    }
}
