// engine --headless --first-frame K --frames N: a sequence rendered in shards is the sequence
// rendered whole, file for file and byte for byte, and each shard writes only its own frames,
// named by their global index. Also the shard options' errors.

#include <doctest/doctest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>
#include <orrery/testing/files.hpp>
#include <orrery/testing/run.hpp>

namespace fs = std::filesystem;
using orrery::testing::read_text;
using orrery::testing::run_program;

namespace {

const std::string engine = ORRERY_PROGRAM_ENGINE;

// A lit sphere going round a Catmull-Rom loop (one lap in 2 s) and a spinning box: every frame
// differs from the next.
fs::path write_animated_scene(const fs::path& dir) {
    REQUIRE(orrery::geometry::write_model(orrery::geometry::sphere(0.6f, 16, 8), dir / "sphere.3d")
                .ok());
    REQUIRE(orrery::geometry::write_model(orrery::geometry::box(1.0f, 1), dir / "box.3d").ok());
    orrery::testing::write_text(
        dir / "scene.xml",
        orrery::testing::scene_text("    <group>\n"
                                    "      <transform>\n"
                                    "        <translate time=\"2\">\n"
                                    "          <point x=\"2\" y=\"0\" z=\"0\"/>\n"
                                    "          <point x=\"0\" y=\"0\" z=\"2\"/>\n"
                                    "          <point x=\"-2\" y=\"0\" z=\"0\"/>\n"
                                    "          <point x=\"0\" y=\"0\" z=\"-2\"/>\n"
                                    "        </translate>\n"
                                    "      </transform>\n"
                                    "      <models><model file=\"sphere.3d\"/></models>\n"
                                    "    </group>\n"
                                    "    <group>\n"
                                    "      <transform><rotate time=\"3\" x=\"0\" y=\"1\" z=\"0\"/>"
                                    "</transform>\n"
                                    "      <models><model file=\"box.3d\"/></models>\n"
                                    "    </group>\n",
                                    "  <lights><light type=\"point\" posx=\"4\" posy=\"6\" "
                                    "posz=\"2\"/></lights>\n"));
    return dir / "scene.xml";
}

orrery::testing::RunResult render(const fs::path& scene, const std::string& pattern,
                                  std::vector<std::string> extra) {
    std::vector<std::string> argv{engine, scene.string(), "--headless", "--size", "48x48", "--fps",
                                  "4",    "--time",       "0.25",       "-o",     pattern};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return run_program(argv);
}

std::set<std::string> files_in(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
        names.insert(entry.path().filename().string());
    }
    return names;
}

} // namespace

TEST_CASE("engine --first-frame: 6 frames in one run equal 3 shards of 2, byte for byte") {
    const fs::path dir = orrery::testing::scratch_dir("shards");
    const fs::path scene = write_animated_scene(dir);
    fs::create_directories(dir / "whole");
    fs::create_directories(dir / "sharded");

    const auto whole = render(scene, (dir / "whole" / "f_%03d.png").string(), {"--frames", "6"});
    REQUIRE_MESSAGE(whole.status == 0, whole.err);
    for (const char* first : {"4", "0", "2"}) { // out of order, as a scheduler may run them
        const auto shard = render(scene, (dir / "sharded" / "f_%03d.png").string(),
                                  {"--first-frame", first, "--frames", "2"});
        REQUIRE_MESSAGE(shard.status == 0, shard.err);
    }
    const std::set<std::string> expected{"f_000.png", "f_001.png", "f_002.png",
                                         "f_003.png", "f_004.png", "f_005.png"};
    CHECK(files_in(dir / "whole") == expected);
    CHECK(files_in(dir / "sharded") == expected);
    for (const std::string& name : expected) {
        CAPTURE(name);
        const std::string a = read_text(dir / "whole" / name);
        REQUIRE(a.size() > 100);
        CHECK(a == read_text(dir / "sharded" / name));
    }
    // The animation moves: neighbouring frames differ, so equal files mean equal frames.
    CHECK(read_text(dir / "whole" / "f_000.png") != read_text(dir / "whole" / "f_001.png"));
    CHECK(read_text(dir / "whole" / "f_003.png") != read_text(dir / "whole" / "f_004.png"));
}

TEST_CASE("engine --first-frame: one shard writes its frames only, named by global index") {
    const fs::path dir = orrery::testing::scratch_dir("one_shard");
    const fs::path scene = write_animated_scene(dir);
    fs::create_directories(dir / "out");
    const auto r = render(scene, (dir / "out" / "f_%d.png").string(), {"--first-frame", "7"});
    REQUIRE_MESSAGE(r.status == 0, r.err);
    CHECK(files_in(dir / "out") == std::set<std::string>{"f_7.png"});
}

TEST_CASE("engine --first-frame: bad uses exit with 2 and write nothing") {
    const fs::path dir = orrery::testing::scratch_dir("shard_errors");
    const fs::path scene = write_animated_scene(dir);
    fs::create_directories(dir / "out");
    // A shard needs a pattern even for one frame: a literal name would collide across shards.
    auto r = render(scene, (dir / "out" / "frame.png").string(), {"--first-frame", "2"});
    CHECK(r.status == 2);
    CHECK(r.err.find("%d") != std::string::npos);
    r = render(scene, (dir / "out" / "f_%d.png").string(), {"--first-frame", "-1"});
    CHECK(r.status == 2);
    r = render(scene, (dir / "out" / "f_%d.png").string(), {"--first-frame", "x"});
    CHECK(r.status == 2);
    r = run_program({engine, scene.string(), "--first-frame", "2"});
    CHECK(r.status == 2);
    CHECK(r.err.find("--headless") != std::string::npos);
    CHECK(files_in(dir / "out").empty());
}
