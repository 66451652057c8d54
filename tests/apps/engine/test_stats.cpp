// engine --headless --stats FILE.json: one record per frame with milliseconds for the passes
// the frame ran, draw calls and the objects and triangles drawn and culled; --no-culling draws
// everything and changes no pixel; a --stats file in a missing folder exits with 2 before
// anything is written. Uses a staged official scene; skips, saying why, without it.

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <orrery/render/image.hpp>
#include <orrery/testing/png.hpp>
#include <orrery/testing/run.hpp>

#include "staged_scenes.hpp"

namespace fs = std::filesystem;

namespace {

const std::string& engine = orrery::test::engine_program;
const fs::path& staged = orrery::test::staged_scenes;
const fs::path out_dir = ORRERY_TEST_OUTPUT_DIR;

bool available() {
    return orrery::test::engine_and_staged_scenes();
}

orrery::testing::RunResult run(const std::string& flags) {
    return orrery::testing::run_program({"/bin/sh", "-c",
                                         "exec '" + engine + "' '" +
                                             (staged / "phase4" / "test_4_1.xml").string() +
                                             "' --headless --size 96x96 " + flags});
}

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

TEST_CASE("engine --headless --stats: a record per frame with pass times, draws and culling") {
    if (!available()) {
        return;
    }
    const fs::path stats = out_dir / "stats.json";
    fs::remove(stats);
    const std::string frames = "-o '" + (out_dir / "stats_%02d.png").string() + "' --frames 3";
    const auto r = run(frames + " --stats '" + stats.string() + "'");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::string json = read_text(stats);
    INFO(json);
    CHECK(json.rfind(R"({"format": "orrery-stats", "version": 1,)", 0) == 0);
    CHECK(orrery::testing::occurrences(json, "\"index\": ") == 3);
    CHECK(json.find("\"index\": 2, \"time\": 0.08,") != std::string::npos); // 25 fps default
    // postfx by default: every pass but the menu (no menu headless).
    for (const char* pass :
         {"{\"scene\": ", ", \"bright\": ", ", \"bloom\": ", ", \"composite\": "}) {
        CAPTURE(std::string(pass));
        CHECK(orrery::testing::occurrences(json, pass) == 3);
    }
    CHECK(orrery::testing::occurrences(json, "\"menu\"") == 0);
    CHECK(orrery::testing::occurrences(json, "\"drawCalls\": ") == 3);
    CHECK(orrery::testing::occurrences(json, "\"trianglesCulled\": ") == 3);
    CHECK(orrery::testing::occurrences(json, "\"shadowTriangles\": ") == 3);
    CHECK(orrery::testing::occurrences(json, "\"lodTrianglesSaved\": ") == 3);
    CHECK(json.find("\"drawCalls\": 0,") == std::string::npos); // the scene draws something

    // The plain resolve has no bright or bloom pass.
    REQUIRE(run(frames + " --no-postfx --stats '" + stats.string() + "'").status == 0);
    const std::string plain = read_text(stats);
    CHECK(orrery::testing::occurrences(plain, "\"bright\"") == 0);
    CHECK(orrery::testing::occurrences(plain, "\"composite\": ") == 3);
}

TEST_CASE(
    "engine --headless --no-culling gives the same picture, --stats in a missing folder exits 2") {
    if (!available()) {
        return;
    }
    const fs::path culled = out_dir / "culled.png";
    const fs::path all = out_dir / "all.png";
    REQUIRE(run("-o '" + culled.string() + "'").status == 0);
    REQUIRE(run("--no-culling -o '" + all.string() + "'").status == 0);
    const auto a = orrery::testing::read_png(culled);
    const auto b = orrery::testing::read_png(all);
    REQUIRE(a.has_value());
    REQUIRE(b.has_value());
    CHECK(*a == *b);

    const fs::path never = out_dir / "never.png";
    fs::remove(never);
    const auto r = run("-o '" + never.string() + "' --stats '" +
                       (out_dir / "no_such_folder" / "s.json").string() + "'");
    CHECK(r.status == 2);
    CHECK(r.err.find("no_such_folder") != std::string::npos);
    CHECK_FALSE(fs::exists(never));
}

TEST_CASE("engine --headless --stats-clock wall: a shadowed scene's shadow pass is timed first") {
    if (!available()) {
        return;
    }
    // test_4_1 with its directional light casting shadows, beside a copy of its box.
    const fs::path dir = out_dir / "stats_clock";
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(staged / "phase4" / "box_2_3.3d", dir / "box_2_3.3d");
    std::string xml = read_text(staged / "phase4" / "test_4_1.xml");
    const std::string light = R"(dirz="0.5"/>)";
    REQUIRE(xml.find(light) != std::string::npos);
    xml.replace(xml.find(light), light.size(), R"(dirz="0.5" shadows="true"/>)");
    std::ofstream(dir / "shadowed.xml") << xml;

    const fs::path stats = dir / "stats.json";
    const auto r = orrery::testing::run_program(
        {engine, (dir / "shadowed.xml").string(), "--headless", "--size", "96x96", "--frames", "2",
         "-o", (dir / "f_%d.png").string(), "--stats", stats.string(), "--stats-clock", "wall"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::string json = read_text(stats);
    INFO(json);
    // In drawing order: the shadow map, then the scene.
    CHECK(orrery::testing::occurrences(json, "\"passMs\": {\"shadow\": ") == 2);
    CHECK(orrery::testing::occurrences(json, ", \"scene\": ") == 3); // the header's, and 2 frames
    CHECK(json.find("\"shadowMaps\": 1,") != std::string::npos);

    const auto bad = orrery::testing::run_program(
        {engine, (dir / "shadowed.xml").string(), "--headless", "--stats", stats.string(),
         "--stats-clock", "cpu", "-o", (dir / "bad.png").string()});
    CHECK(bad.status == 2);
    CHECK(bad.err.find("--stats-clock") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "bad.png"));
}
