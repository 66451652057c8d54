// engine --check / --inspect end to end: the real binary, its exit status, stdout and stderr.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

#include <orrery/testing/files.hpp>
#include <orrery/testing/run.hpp>

namespace fs = std::filesystem;

namespace {

namespace test = orrery::testing;

struct Run {
    int status = -1;
    std::string out;
    std::string err;
};

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

// The engine with `args` as a shell would split them (the cases quote paths themselves).
Run engine(const std::string& args) {
    const test::RunResult r = test::run_program(
        {"/bin/sh", "-c", "exec '" + std::string(ORRERY_PROGRAM_ENGINE) + "' " + args});
    return {r.status, r.out, r.err};
}

// A strict JSON syntax check (RFC 8259 grammar, no extensions), enough to know other tools can
// read the output.
class JsonCheck {
public:
    explicit JsonCheck(const std::string& s) : s_(s) {}
    bool valid() {
        ws();
        if (!value(0)) {
            return false;
        }
        ws();
        return i_ == s_.size();
    }

private:
    bool value(int depth) {
        if (depth > 64 || i_ >= s_.size()) {
            return false;
        }
        const char c = s_[i_];
        if (c == '{') {
            return object(depth);
        }
        if (c == '[') {
            return array(depth);
        }
        if (c == '"') {
            return string();
        }
        if (c == '-' || (c >= '0' && c <= '9')) {
            return number();
        }
        return literal("true") || literal("false") || literal("null");
    }
    bool object(int depth) {
        ++i_;
        ws();
        if (peek('}')) {
            return true;
        }
        do {
            ws();
            if (!string()) {
                return false;
            }
            ws();
            if (!peek(':')) {
                return false;
            }
            ws();
            if (!value(depth + 1)) {
                return false;
            }
            ws();
        } while (peek(','));
        return peek('}');
    }
    bool array(int depth) {
        ++i_;
        ws();
        if (peek(']')) {
            return true;
        }
        do {
            ws();
            if (!value(depth + 1)) {
                return false;
            }
            ws();
        } while (peek(','));
        return peek(']');
    }
    bool string() {
        if (!peek('"')) {
            return false;
        }
        while (i_ < s_.size() && s_[i_] != '"') {
            if (static_cast<unsigned char>(s_[i_]) < 0x20) {
                return false;
            }
            i_ += (s_[i_] == '\\') ? 2U : 1U;
        }
        return peek('"');
    }
    bool number() {
        const std::size_t start = i_;
        peek('-');
        if (!digits()) {
            return false;
        }
        if (s_[start] == '-' ? s_[start + 1] == '0' && i_ - start > 2
                             : s_[start] == '0' && i_ - start > 1) {
            return false; // leading zero
        }
        if (peek('.') && !digits()) {
            return false;
        }
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            ++i_;
            if (!peek('+')) {
                peek('-');
            }
            return digits();
        }
        return true;
    }
    bool digits() {
        const std::size_t start = i_;
        while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') {
            ++i_;
        }
        return i_ > start;
    }
    bool literal(const char* word) {
        const std::string w(word);
        if (s_.compare(i_, w.size(), w) == 0) {
            i_ += w.size();
            return true;
        }
        return false;
    }
    bool peek(char c) {
        if (i_ < s_.size() && s_[i_] == c) {
            ++i_;
            return true;
        }
        return false;
    }
    void ws() {
        while (i_ < s_.size() &&
               (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) {
            ++i_;
        }
    }
    const std::string& s_;
    std::size_t i_ = 0;
};

// The numbers of the first JSON array after `"key": ` at or after `from`.
std::vector<double> numbers_after(const std::string& json, const std::string& key,
                                  std::size_t from = 0) {
    std::vector<double> out;
    const std::size_t at = json.find("\"" + key + "\": [", from);
    if (at == std::string::npos) {
        return out;
    }
    const char* p = json.c_str() + json.find('[', at) + 1;
    while (*p != ']') {
        char* end = nullptr;
        out.push_back(std::strtod(p, &end));
        p = end;
        while (*p == ',' || *p == ' ') {
            ++p;
        }
    }
    return out;
}

fs::path write_box(const fs::path& dir) {
    const fs::path path = dir / "box.3d";
    REQUIRE(orrery::geometry::write_model(orrery::geometry::box(2.0F, 3), path).ok());
    return path;
}

} // namespace

TEST_CASE("engine: --help, no mode, unknown options") {
    const Run help = engine("--help");
    CHECK(help.status == 0);
    CHECK(help.out.find("--check") != std::string::npos);
    CHECK(help.out.find("--inspect") != std::string::npos);
    CHECK(help.out.find("--time") != std::string::npos);
    const fs::path dir = test::scratch_dir("cli-modes");
    write_box(dir);
    test::write_text(dir / "s.xml",
                     test::scene_text("<models><model file=\"box.3d\"/></models>\n"));
    const std::string scene = shell_quote((dir / "s.xml").string());
    // No mode flag is the window mode (apps/engine/window_mode.cpp) when the engine has one;
    // without a display it refuses in one line that points to --headless. Without the window
    // mode the engine asks for a mode. Either way: status 2, and no window opens here.
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    const Run no_mode = engine(scene);
    CHECK(no_mode.status == 2);
    CHECK((no_mode.err.find("choose one mode") != std::string::npos ||
           no_mode.err.find("--headless") != std::string::npos));
    CHECK(engine(scene + " --check --inspect").status == 2);
    // A bad argument: one line in the engine's format, not the argument parser's two.
    const Run unknown = engine(scene + " --frobnicate");
    CHECK(unknown.status == 2);
    CHECK(unknown.err.find("engine: error: ") == 0);
    CHECK(unknown.err.find("--frobnicate") != std::string::npos);
    CHECK(std::count(unknown.err.begin(), unknown.err.end(), '\n') == 1);
    CHECK(engine(scene + " --inspect --time abc").status == 2);
    CHECK(engine(scene + " --check --time 1").status == 2);
    CHECK(engine("--check").status == 2); // no scene
    // --look takes modern or course; anything else is a bad argument, before any picture.
    CHECK(help.out.find("--look") != std::string::npos);
    const fs::path out = dir / "look.png";
    const Run look = engine(scene + " --headless --look fancy -o " + shell_quote(out.string()));
    CHECK(look.status == 2);
    CHECK(look.err.find("--look") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE("engine --check: silent success on a good scene") {
    const fs::path dir = test::scratch_dir("cli-check-good");
    write_box(dir);
    test::write_text(dir / "good.xml",
                     test::scene_text("<models><model file=\"box.3d\"/></models>\n"));
    const Run r = engine(shell_quote((dir / "good.xml").string()) + " --check");
    CHECK(r.status == 0);
    CHECK(r.out.empty());
    CHECK(r.err.empty());
}

TEST_CASE("engine --check: one file:line: error: line per problem, exit 2") {
    const fs::path dir = test::scratch_dir("cli-check-bad");
    write_box(dir);
    test::write_text(dir / "broken.3d", "garbage\n");
    test::write_text(dir / "fake.jpg", "not an image");
    const fs::path xml = dir / "bad.xml";
    // Parse problems first: every missing file is listed.
    test::write_text(xml, test::scene_text("<models>\n"
                                           "<model file=\"gone1.3d\"/>\n" // line 9
                                           "<model file=\"box.3d\"/>\n"
                                           "<model file=\"gone2.3d\"/>\n" // line 11
                                           "</models>\n"));
    Run r = engine(shell_quote(xml.string()) + " --check");
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(xml.string() + ":9: error: model file 'gone1.3d' not found") == 0);
    CHECK(r.err.find("\n" + xml.string() + ":11: error: model file 'gone2.3d' not found") !=
          std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
    // Content problems: a model that does not parse and a texture that is no image.
    test::write_text(xml, test::scene_text("<models>\n"
                                           "<model file=\"broken.3d\"/>\n" // line 9
                                           "<model file=\"box.3d\"><texture file=\"fake.jpg\"/>"
                                           "</model>\n" // line 10
                                           "</models>\n"));
    r = engine(shell_quote(xml.string()) + " --check");
    CHECK(r.status == 2);
    CHECK(r.err.find(xml.string() + ":9: error: cannot load model 'broken.3d': ") == 0);
    CHECK(r.err.find(xml.string() + ":10: error: texture 'fake.jpg'") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 2);
}

TEST_CASE("engine --check: a model file's materials and images are checked, its warnings shown") {
    const fs::path dir = test::scratch_dir("cli-check-models");
    test::write_text(dir / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 0 -1\n"
                                    "usemtl brick\nf 1 2 3\nusemtl nowhere\nf 1 2 3\n");
    test::write_text(dir / "m.mtl", "newmtl brick\nKd 1 0 0\nmap_Kd tex/brick.png\n");
    const fs::path xml = dir / "models.xml";
    test::write_text(xml, test::scene_text("<models>\n"
                                           "<model file=\"m.obj\"/>\n" // line 9
                                           "</models>\n"));
    // The map_Kd image is missing: an error at the <model>'s line naming image and model; the
    // undefined material is a warning there too, printed first.
    Run r = engine(shell_quote(xml.string()) + " --check");
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(xml.string() + ":9: warning: model 'm.obj': ") == 0);
    CHECK(r.err.find("'nowhere' is not defined") != std::string::npos);
    CHECK(r.err.find(xml.string() + ":9: error: texture 'tex/brick.png' of model 'm.obj': ") !=
          std::string::npos);
    // With the image there the scene passes, the warning stays.
    const fs::path png = dir / "tex" / "brick.png";
    fs::create_directories(png.parent_path());
    // A 1 x 1 PNG (IHDR, IDAT, IEND), written here byte for byte.
    const unsigned char pixel[] = {
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
        0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
        0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x78,
        0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0xc9, 0xfe, 0x92,
        0xef, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
    test::write_text(png, std::string(reinterpret_cast<const char*>(pixel), sizeof(pixel)));
    r = engine(shell_quote(xml.string()) + " --check");
    CHECK(r.status == 0);
    CHECK(r.err.find(":9: warning: ") != std::string::npos);
    CHECK(r.err.find("error") == std::string::npos);
    // A broken .glb: exit 2, the file and what is wrong with it.
    test::write_text(dir / "bad.glb", "glTX\x02\x00\x00\x00");
    test::write_text(xml, test::scene_text("<models>\n<model file=\"bad.glb\"/>\n</models>\n"));
    r = engine(shell_quote(xml.string()) + " --check");
    CHECK(r.status == 2);
    CHECK(r.err.find((dir / "bad.glb").string() + ": not a GLB file") != std::string::npos);
}

TEST_CASE("engine --check: a <skybox> with a missing or undecodable image is a file:line error") {
    const fs::path dir = test::scratch_dir("cli-check-sky");
    write_box(dir);
    test::write_text(dir / "fake.png", "not an image");
    const fs::path xml = dir / "sky.xml";
    const std::string models = "<models><model file=\"box.3d\"/></models>\n";
    // scene_text() puts the extra element on line 7.
    test::write_text(xml, test::scene_text(models, "<skybox file=\"gone.png\"/>\n"));
    Run r = engine(shell_quote(xml.string()) + " --check");
    CHECK(r.status == 2);
    CHECK(r.err.find(xml.string() + ":7: error: skybox image 'gone.png' not found") == 0);
    test::write_text(xml, test::scene_text(models, "<skybox file=\"fake.png\"/>\n"));
    r = engine(shell_quote(xml.string()) + " --check");
    CHECK(r.status == 2);
    CHECK(r.err.find(xml.string() + ":7: error: skybox image 'fake.png': ") == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

TEST_CASE("engine --check: every staged official scene passes") {
    const fs::path staged{ORRERY_STAGED_CONFORMANCE_DIR};
    if (staged.empty() || !fs::is_directory(staged / "phase1")) {
        MESSAGE("skipped: no staged conformance data (ORRERY_STAGED_CONFORMANCE_DIR = '"
                << staged.string() << "'; needs ORRERY_CONFORMANCE_DIR and the generator)");
        return;
    }
    int count = 0;
    for (const char* phase : {"phase1", "phase2", "phase3", "phase4", "phase4-course"}) {
        for (const auto& entry : fs::directory_iterator(staged / phase)) {
            if (entry.path().extension() != ".xml") {
                continue;
            }
            CAPTURE(entry.path().string());
            const Run r = engine(shell_quote(entry.path().string()) + " --check");
            CHECK(r.status == 0);
            CHECK(r.err.empty());
            ++count;
        }
    }
    // The course's 17 scenes plus test_4_7.xml, which cmake/OrreryConformance.cmake stages for
    // 4_7.png (test_4_6 with finer meshes at 800x800), and phase 4 again in phase4-course/ (the
    // course's texture mapping: 4_1-4_6 and 4_7).
    CHECK(count == 25);
}

TEST_CASE("engine --inspect: valid JSON with the documented fields and the frame at --time") {
    const fs::path dir = test::scratch_dir("cli-inspect");
    write_box(dir);
    test::touch(dir / "t.png");
    test::write_text(
        dir / "s.xml",
        test::scene_text("<transform><translate x=\"1\" y=\"2\" z=\"3\"/></transform>\n"
                         "<group><transform><rotate time=\"4\" x=\"0\" y=\"1\" z=\"0\"/>"
                         "</transform><models><model file=\"box.3d\"><texture file=\"t.png\"/>"
                         "<color><diffuse R=\"255\" G=\"0\" B=\"51\"/></color></model></models>"
                         "</group>\n",
                         "<lights><light type=\"spotlight\" posx=\"0\" posy=\"5\" posz=\"0\" "
                         "dirx=\"0\" diry=\"-1\" dirz=\"0\" cutoff=\"20\" outerCutoff=\"30\"/>"
                         "</lights>\n"));
    const std::string scene = shell_quote((dir / "s.xml").string());
    const Run r = engine(scene + " --inspect --time 1");
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    CHECK(JsonCheck(r.out).valid());
    for (const char* key :
         {"\"camera\"", "\"position\"", "\"view\"", "\"projection\"", "\"lights\"", "\"draws\"",
          "\"model\": \"box.3d\"", "\"world\"", "\"material\"", "\"texture\": \"t.png\"",
          "\"type\": \"spot\"", "\"outerCutoff\": 30", "\"lit\": true", "\"time\": 1"}) {
        CAPTURE(key);
        CHECK(r.out.find(key) != std::string::npos);
    }
    CHECK(numbers_after(r.out, "view").size() == 16);
    CHECK(numbers_after(r.out, "projection").size() == 16);
    CHECK(numbers_after(r.out, "diffuse", r.out.find("\"material\"")) ==
          std::vector<double>{1.0, 0.0, 0.2});
    // At t = 1 the inner group has turned a quarter (90° about Y) and sits at (1, 2, 3):
    // column-major, so the first column is the image of +X = (0, 0, -1).
    const std::vector<double> world = numbers_after(r.out, "world");
    REQUIRE(world.size() == 16);
    const std::array<double, 16> expected = {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 2, 3, 1};
    for (std::size_t i = 0; i < 16; ++i) {
        CAPTURE(i);
        CHECK(world[i] == doctest::Approx(expected[i]).epsilon(1e-6));
    }
    // Default time is 0: no rotation yet.
    const Run zero = engine(scene + " --inspect");
    REQUIRE(zero.status == 0);
    CHECK(numbers_after(zero.out, "world") ==
          std::vector<double>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1});
}

TEST_CASE("engine --inspect: file names that need JSON escapes stay valid JSON") {
    const fs::path dir = test::scratch_dir("cli-inspect-escape");
    fs::create_directories(dir / "we\"ird");
    REQUIRE(orrery::geometry::write_model(orrery::geometry::box(1.0F, 1), dir / "we\"ird" / "x.3d")
                .ok());
    // In the XML: a quote as &quot; and a Windows separator.
    test::write_text(dir / "s.xml", test::scene_text("<models><model file=\"we&quot;ird\\x.3d\"/>"
                                                     "</models>\n"));
    const Run r = engine(shell_quote((dir / "s.xml").string()) + " --inspect");
    REQUIRE(r.status == 0);
    CHECK(JsonCheck(r.out).valid());
    CHECK(r.out.find("\"model\": \"we\\\"ird/x.3d\"") != std::string::npos);
}

TEST_CASE("engine --inspect: a bad scene prints errors and no JSON") {
    const fs::path dir = test::scratch_dir("cli-inspect-bad");
    test::write_text(dir / "s.xml", "<world>\n<camera/>\n</world>\n");
    const Run r = engine(shell_quote((dir / "s.xml").string()) + " --inspect");
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find((dir / "s.xml").string() + ":1: error: <world> has no <group>\n") == 0);
    CHECK(r.err.find((dir / "s.xml").string() + ":2: error: <camera> is missing <position>\n") !=
          std::string::npos);
}
