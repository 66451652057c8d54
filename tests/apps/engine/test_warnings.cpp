// The model files' warnings (what a file carries that is not drawn) in normal runs: --headless
// and --inspect --pick print them once on stderr at load, `--quiet` silences them; --check always
// prints them (test_cli.cpp). OSMesa renders the picture (label gl).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include <orrery/testing/files.hpp>
#include <orrery/testing/run.hpp>

namespace fs = std::filesystem;
namespace test = orrery::testing;

TEST_CASE("engine: a model file's warnings are printed once at load, --quiet silences them") {
    const fs::path dir = test::scratch_dir("engine-warnings");
    // A material `usemtl` names that no library defines, and an MTL statement Orrery ignores.
    test::write_text(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 0 -1\n"
                                    "usemtl red\nf 1 2 3\nusemtl nowhere\nf 1 2 3\n");
    test::write_text(dir / "m.mtl", "newmtl red\nKd 1 0 0\nKq 1\n");
    const fs::path xml = dir / "warned.xml";
    test::write_text(xml, test::scene_text("<models>\n"
                                           "<model file=\"m.obj\"/>\n" // line 9
                                           "</models>\n"));
    const std::string engine = ORRERY_PROGRAM_ENGINE;
    const std::string prefix = xml.string() + ":9: warning: model 'm.obj': ";
    const fs::path png = dir / "out.png";
    const std::vector<std::string> headless{engine,  xml.string(), "--headless", "--size",
                                            "32x32", "-o",         png.string()};

    test::RunResult r = test::run_program(headless);
    REQUIRE_MESSAGE(r.status == 0, r.err);
    CHECK(fs::exists(png));
    CHECK(r.err.find(prefix) == 0);
    CHECK(test::occurrences(r.err, "'nowhere' is not defined") == 1);
    CHECK(test::occurrences(r.err, "unknown MTL statement 'Kq'") == 1);
    CHECK(test::occurrences(r.err, ": warning: ") == 2); // each once, however many frames
    CHECK(r.err.find("error") == std::string::npos);

    std::vector<std::string> frames = headless;
    frames.back() = (dir / "f%d.png").string();
    frames.insert(frames.end(), {"--frames", "3"});
    r = test::run_program(frames);
    REQUIRE_MESSAGE(r.status == 0, r.err);
    CHECK(test::occurrences(r.err, ": warning: ") == 2);

    std::vector<std::string> quiet = headless;
    quiet.push_back("--quiet");
    r = test::run_program(quiet);
    REQUIRE_MESSAGE(r.status == 0, r.err);
    CHECK(r.err.empty());

    r = test::run_program({engine, xml.string(), "--inspect", "--pick", "1,1", "--size", "32x32"});
    CHECK(r.status == 0);
    CHECK(test::occurrences(r.err, ": warning: ") == 2);
    r = test::run_program(
        {engine, xml.string(), "--inspect", "--pick", "1,1", "--size", "32x32", "--quiet"});
    CHECK(r.status == 0);
    CHECK(r.err.empty());

    // --check prints them, --quiet or not: listing problems is what it is for.
    r = test::run_program({engine, xml.string(), "--check", "--quiet"});
    CHECK(r.status == 0);
    CHECK(test::occurrences(r.err, ": warning: ") == 2);
}
