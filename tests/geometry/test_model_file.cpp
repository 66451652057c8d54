// Model files: exact .3d and OBJ round trips, atomic writes, and malformed input reported as
// file:line: what is wrong.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#if defined(__unix__)
#include <sys/stat.h>
#endif

#include <orrery/geometry/bezier.hpp>
#include <orrery/geometry/input_text.hpp>
#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

namespace geo = orrery::geometry;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(ORRERY_TEST_OUTPUT_DIR) / "model_file" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// "m<k><ext>", built by appending (g++ 12 warns falsely on "m" + std::string at -O2 and up).
std::string numbered(std::size_t k, const char* ext) {
    std::string name = "m";
    name += std::to_string(k);
    name += ext;
    return name;
}

std::size_t entries(const fs::path& dir) {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Floats whose text form is easy to get wrong.
geo::MeshData awkward_mesh() {
    geo::MeshData m;
    const float values[] = {0.1f,
                            1.0f / 3.0f,
                            -0.0f,
                            std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::min(),
                            std::numeric_limits<float>::denorm_min(),
                            std::nextafter(1.0f, 2.0f),
                            -123456.789f,
                            1e-30f};
    for (float a : values) {
        m.positions.emplace_back(a, -a, a * 0.5f);
        m.normals.emplace_back(0.6f, 0.0f, -0.8f);
        m.uvs.emplace_back(std::abs(a) < 1 ? std::abs(a) : 0.5f, 0.7f);
    }
    m.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 8, 7, 6};
    return m;
}

bool bit_identical(const geo::MeshData& a, const geo::MeshData& b) {
    // operator== says -0 == 0; the files must keep the sign too.
    if (!(a == b)) {
        return false;
    }
    for (std::size_t i = 0; i < a.vertex_count(); ++i) {
        for (int c = 0; c < 3; ++c) {
            if (std::signbit(a.positions[i][c]) != std::signbit(b.positions[i][c])) {
                return false;
            }
        }
    }
    return true;
}

const char* const good_3d = "orrery-3d 1\n"
                            "vertices 3\n"
                            "triangles 1\n"
                            "layout position normal uv\n"
                            "0 0 0 0 0 1 0 0\n"
                            "1 0 0 0 0 1 1 0\n"
                            "0 1 0 0 0 1 0 1\n"
                            "0 1 2\n";

std::string header(const std::string& vertices, const std::string& triangles) {
    return "orrery-3d 1\nvertices " + vertices + "\ntriangles " + triangles +
           "\nlayout position normal uv\n";
}

} // namespace

TEST_CASE(".3d: write then read is bit-exact for every primitive, tangents and the teapot") {
    const fs::path dir = scratch("roundtrip");
    std::vector<geo::MeshData> meshes = {
        geo::plane(2, 3),
        geo::box(2, 3),
        geo::sphere(1, 10, 10),
        geo::cone(1, 2, 4, 3),
        geo::cylinder(0.3f, 7, 9, 2, geo::Tangents::Yes),
        geo::torus(0.25f, 1.75f, 12, 8, geo::Tangents::Yes),
        awkward_mesh(),
        geo::MeshData{},
    };
    meshes.push_back(geo::tessellate(
        geo::read_patches(fs::path(ORRERY_SOURCE_DIR) / "data" / "teapot.patch").value(), 10));
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        INFO("mesh " << k);
        const fs::path path = dir / numbered(k, ".3d");
        const auto written = geo::write_model(meshes[k], path);
        REQUIRE_MESSAGE(written.ok(), (written.ok() ? "" : written.error().describe()));
        const auto read = geo::read_model(path);
        REQUIRE_MESSAGE(read.ok(), (read.ok() ? "" : read.error().describe()));
        CHECK(bit_identical(*read, meshes[k]));
        // The text parser is the same: CRLF line endings read identically.
        std::string text = geo::format_3d(meshes[k]);
        std::string crlf;
        for (char c : text) {
            crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        }
        const auto from_crlf = geo::parse_3d(crlf, "crlf.3d");
        REQUIRE(from_crlf.ok());
        CHECK(bit_identical(*from_crlf, meshes[k]));
        // No final newline, or extra blank lines at the end, are fine too.
        CHECK(geo::parse_3d(text.substr(0, text.size() - 1), "x.3d").ok());
        CHECK(geo::parse_3d(text + "\n\n  \n", "x.3d").ok());
    }
    CHECK(entries(dir) == meshes.size()); // no temporary left behind
}

TEST_CASE("OBJ: write then read gives the same mesh (tangents are not stored)") {
    const fs::path dir = scratch("obj");
    const std::vector<geo::MeshData> meshes = {geo::plane(2, 3),       geo::box(2, 1),
                                               geo::sphere(1, 6, 4),   geo::cone(1, 2, 4, 3),
                                               geo::torus(1, 2, 5, 4), awkward_mesh()};
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        INFO("mesh " << k);
        const fs::path path = dir / numbered(k, ".OBJ"); // any case
        REQUIRE(geo::write_model(meshes[k], path).ok());
        const std::string text = slurp(path);
        CHECK(text.find("\nv ") != std::string::npos);
        CHECK(text.find("\nf 1/1/1 ") != std::string::npos);
        const auto read = geo::read_model(path);
        REQUIRE_MESSAGE(read.ok(), (read.ok() ? "" : read.error().describe()));
        CHECK(bit_identical(*read, meshes[k]));
    }
    geo::MeshData with_tangents = geo::sphere(1, 4, 3, geo::Tangents::Yes);
    REQUIRE(geo::write_model(with_tangents, dir / "t.obj").ok());
    with_tangents.tangents.clear();
    CHECK(*geo::read_model(dir / "t.obj") == with_tangents);
}

TEST_CASE("OBJ reader: polygons, relative indices, missing vt and vn") {
    const auto quad = geo::parse_obj("# a unit square\n"
                                     "o square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                     "s off\nf 1 2 3 -1\n",
                                     "quad.obj");
    REQUIRE_MESSAGE(quad.ok(), (quad.ok() ? "" : quad.error().describe()));
    CHECK(quad->vertex_count() == 4);
    CHECK(quad->indices == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    CHECK(quad->normals == std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));
    CHECK(quad->uvs == std::vector<glm::vec2>(4, glm::vec2(0, 0)));
    const auto textured = geo::parse_obj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.25\nvn 0 0 1\nf 1/1/1 2/1/1 3//1\n", "t.obj");
    REQUIRE(textured.ok());
    CHECK(textured->uvs == std::vector<glm::vec2>{{0.5f, 0.25f}, {0.5f, 0.25f}, {0, 0}});
}

TEST_CASE(".3d reader: malformed files report file:line and what is wrong") {
    struct Bad {
        std::string text;
        int line;
        std::string message;
    };
    const std::string v1 = "0 0 0 0 0 1 0 0\n";
    const std::string v3 = v1 + "1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n";
    const std::vector<Bad> cases = {
        {"", 1, "empty file, expected the header 'orrery-3d 1'"},
        {"\n\n", 1, "empty file, expected the header 'orrery-3d 1'"},
        {"hello 1\n", 1, "not an orrery-3d model: expected 'orrery-3d 1', got 'hello 1'"},
        {"orrery-3d 2\n", 1, "unsupported orrery-3d version 2 (this reader knows version 1)"},
        {"orrery-3d x\n", 1, "bad header: expected 'orrery-3d 1', got 'orrery-3d x'"},
        {"orrery-3d 1 extra\n", 1, "bad header: expected 'orrery-3d 1', got 'orrery-3d 1 extra'"},
        {"orrery-3d 1\n", 2, "unexpected end of file, expected 'vertices COUNT'"},
        {"orrery-3d 1\nvertex 3\n", 2, "expected 'vertices COUNT', got 'vertex 3'"},
        {"orrery-3d 1\nvertices -3\n", 2, "bad vertices count: expected a whole number, got '-3'"},
        {"orrery-3d 1\nvertices 3 4\n", 2, "unexpected text after the vertices count: '4'"},
        {"orrery-3d 1\nvertices 99999999999\n", 2,
         "vertices count 99999999999 is larger than 32-bit indices allow (4294967295)"},
        {"orrery-3d 1\nvertices 99999999999999999999999\n", 2,
         "bad vertices count: whole number '99999999999999999999999' is too large"},
        {"orrery-3d 1\nvertices 3\ntriangles x\n", 3,
         "bad triangles count: expected a whole number, got 'x'"},
        {"orrery-3d 1\nvertices 3\ntriangles 2000000000\nlayout position normal uv\n", 3,
         "triangle count 2000000000 needs more than 4294967295 indices"},
        {"orrery-3d 1\nvertices 3\ntriangles 1\nlayout position uv\n", 4,
         "expected 'layout position normal uv' or 'layout position normal uv tangent', got "
         "'layout position uv'"},
        {header("3", "1") + v1 + v1, 7, "unexpected end of file, expected vertex 3 of 3"},
        {header("3", "1") + "0 0 0 0 0 1 0\n", 5, "vertex 1: expected 8 numbers, got 7"},
        {header("3", "1") + "0 0 0 0 0 1 0 0 0\n", 5, "vertex 1: expected 8 numbers, got more"},
        {header("3", "1") + "0 0 abc 0 0 1 0 0\n", 5, "vertex 1: expected a number, got 'abc'"},
        {header("3", "1") + v1 + "0 nan 0 0 0 1 0 0\n", 6, "vertex 2: number 'nan' is not finite"},
        {header("3", "1") + "0 0 0 0 0 -inf 0 0\n", 5, "vertex 1: number '-inf' is not finite"},
        {header("3", "1") + "1e999 0 0 0 0 1 0 0\n", 5,
         "vertex 1: number '1e999' is out of the float range"},
        {header("3", "1") + "0,0,0 0 0 1 0 0 0 0\n", 5, "vertex 1: expected a number, got '0,0,0'"},
        {header("3", "1") + v3, 8, "unexpected end of file, expected triangle 1 of 1"},
        {header("3", "1") + v3 + "0 1 3\n", 8, "triangle 1: index 3 is out of range (3 vertices)"},
        {header("3", "1") + v3 + "0 -1 2\n", 8, "triangle 1: expected a whole number, got '-1'"},
        {header("3", "1") + v3 + "0 1.5 2\n", 8, "triangle 1: expected a whole number, got '1.5'"},
        {header("3", "1") + v3 + "0 1\n", 8, "triangle 1: expected 3 indices, got 2"},
        {header("3", "1") + v3 + "0 1 2 0\n", 8, "triangle 1: expected 3 indices, got more"},
        {header("3", "2") + v3 + "0 1 2\n", 9, "unexpected end of file, expected triangle 2 of 2"},
        {header("3", "1") + v3 + "0 1 2\ngarbage\n", 9,
         "unexpected text after the last triangle (the header says 1 triangles)"},
        {header("3", "1") + v3 + "0 1 2\n0 1 2\n", 9,
         "unexpected text after the last triangle (the header says 1 triangles)"},
        // A count far beyond the file: no allocation for it, an error where the file runs out.
        {header("4000000000", "1") + v3 + "0 1 2\n", 8, "vertex 4: expected 8 numbers, got 3"},
        // The number rule (input_text.hpp): one sign only, as in the scene reader.
        {header("3", "1") + "+-1 0 0 0 0 1 0 0\n", 5, "vertex 1: expected a number, got '+-1'"},
        {header("3", "1") + "0 ++1 0 0 0 1 0 0\n", 5, "vertex 1: expected a number, got '++1'"},
        {header("3", "1") + "0 0 0x10 0 0 1 0 0\n", 5, "vertex 1: expected a number, got '0x10'"},
        // Input bytes that are not printable UTF-8 are escaped in messages, never copied raw.
        {header("3", "1") + "0 \xff\xfe\x1b[2J 0 0 0 1 0 0\n", 5,
         "vertex 1: expected a number, got '\\xFF\\xFE\\x1B[2J'"},
        {header("3", "1") + "0 0 \xc3\xa9t\xc3\xa9 0 0 1 0 0\n", 5,
         "vertex 1: expected a number, got '\xc3\xa9t\xc3\xa9'"},
        {header("3", "1") + "0 0 \xed\xa0\x80 0 0 1 0 0\n", 5,
         "vertex 1: expected a number, got '\\xED\\xA0\\x80'"},
    };
    REQUIRE(geo::parse_3d(good_3d, "good.3d").ok());
    CHECK(cases.size() >= 20);
    for (const Bad& c : cases) {
        INFO(c.text);
        const auto r = geo::parse_3d(c.text, "bad.3d");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().file == "bad.3d");
        CHECK(r.error().line == c.line);
        CHECK(r.error().message == c.message);
        CHECK(r.error().describe() == "bad.3d:" + std::to_string(c.line) + ": " + c.message);
    }
}

TEST_CASE("OBJ reader: malformed files report file:line and what is wrong") {
    struct Bad {
        const char* text;
        int line;
        const char* message;
    };
    const Bad cases[] = {
        {"v 1 2\n", 1, "'v' takes 3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b), got 2"},
        {"v 0 0 0\nv 1 2 x\n", 2, "'v': expected a number, got 'x'"},
        {"v 1 2 3 4 5\n", 1, "'v' takes 3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b), got 5"},
        {"vn nan 0 0\n", 1, "'vn': number 'nan' is not finite"},
        {"f 1 2 3\n", 1, "face: position index 1 is out of range (0 so far)"},
        {"v 0 0 0\nv 1 0 0\nf 1 2\n", 3, "face needs at least 3 corners, got 2"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", 4,
         "face: texture coordinate index 1 is out of range (0 so far)"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", 4, "face: expected a position index, got 'x'"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", 4,
         "face: position index 0 is out of range (3 so far)"},
        {"v 0 0 0\nfo 1 2 3\n", 2, "unsupported OBJ statement 'fo'"},
    };
    for (const Bad& c : cases) {
        INFO(c.text);
        const auto r = geo::parse_obj(c.text, "bad.obj");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().line == c.line);
        CHECK(r.error().message == c.message);
    }
    const auto collinear = geo::parse_obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "line.obj");
    REQUIRE_FALSE(collinear.ok());
    CHECK(collinear.error().message ==
          "position 1 has no normal and its faces have no area to derive one");
}

TEST_CASE("write_model is atomic: failures leave nothing behind and keep existing files") {
    const fs::path dir = scratch("atomic");
    const geo::MeshData mesh = geo::sphere(1, 4, 3);
    // A missing folder.
    const auto missing = geo::write_model(mesh, dir / "no" / "such" / "x.3d");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().describe().find("x.3d: cannot write: ") != std::string::npos);
    // The target is a directory: the rename fails, the temporary is removed.
    fs::create_directory(dir / "taken.3d");
    CHECK_FALSE(geo::write_model(mesh, dir / "taken.3d").ok());
    CHECK(entries(dir) == 1);
    CHECK(fs::is_directory(dir / "taken.3d"));
    // An invalid mesh is refused before anything is written.
    geo::MeshData broken = mesh;
    broken.indices.back() = 1000;
    std::ofstream(dir / "keep.3d") << "old";
    const auto refused = geo::write_model(broken, dir / "keep.3d");
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().message.find("refusing to write an invalid mesh") == 0);
    CHECK(slurp(dir / "keep.3d") == "old");
    // A good write replaces the old file whole.
    REQUIRE(geo::write_model(mesh, dir / "keep.3d").ok());
    CHECK(*geo::read_model(dir / "keep.3d") == mesh);
    CHECK(entries(dir) == 2);
#if defined(__unix__)
    // Something that is not a regular file is never replaced (atomic replacement of a device
    // or a pipe would swap it for a plain file).
    const fs::path fifo = dir / "pipe.3d";
    if (::mkfifo(fifo.c_str(), 0600) == 0) {
        const auto special = geo::write_model(mesh, fifo);
        REQUIRE_FALSE(special.ok());
        CHECK(special.error().message == "cannot write: it exists and is not a regular file");
        CHECK(fs::is_fifo(fifo));
        fs::remove(fifo);
    }
#endif
    const auto absent = geo::read_model(dir / "absent.3d");
    REQUIRE_FALSE(absent.ok());
    CHECK(absent.error().describe().find("absent.3d: cannot open: ") != std::string::npos);
    const auto folder = geo::read_model(dir);
    REQUIRE_FALSE(folder.ok());
    CHECK(folder.error().message == "is a directory, not a file");
}

TEST_CASE("the number rule: parse_number, and every model reader applies it") {
    struct Row {
        const char* token;
        geo::NumberStatus status;
        float value; ///< when Ok
    };
    const float max = std::numeric_limits<float>::max();
    const Row rows[] = {
        {"1", geo::NumberStatus::Ok, 1.0f},
        {"+2", geo::NumberStatus::Ok, 2.0f},
        {"-0.5", geo::NumberStatus::Ok, -0.5f},
        {".5", geo::NumberStatus::Ok, 0.5f},
        {"5.", geo::NumberStatus::Ok, 5.0f},
        {"1e-3", geo::NumberStatus::Ok, 1e-3f},
        {"1E+3", geo::NumberStatus::Ok, 1000.0f},
        {"000", geo::NumberStatus::Ok, 0.0f},
        {"3.4028235e38", geo::NumberStatus::Ok, max},
        {"1e-40", geo::NumberStatus::Ok, 1e-40f}, // a denormal float
        // Below the smallest float: the nearest float, zero, as every value rounds to its nearest.
        {"1e-50", geo::NumberStatus::Ok, 0.0f},
        {"-1e-50", geo::NumberStatus::Ok, -0.0f},
        {"0.0000000000000000000000000000000000000000000000000000001", geo::NumberStatus::Ok, 0.0f},
        {"1e-99999999999999999999", geo::NumberStatus::Ok, 0.0f},
        {"", geo::NumberStatus::Empty, 0.0f},
        {"+-1", geo::NumberStatus::Invalid, 0.0f},
        {"-+1", geo::NumberStatus::Invalid, 0.0f},
        {"++1", geo::NumberStatus::Invalid, 0.0f},
        {"+", geo::NumberStatus::Invalid, 0.0f},
        {"-", geo::NumberStatus::Invalid, 0.0f},
        {".", geo::NumberStatus::Invalid, 0.0f},
        {"1e", geo::NumberStatus::Invalid, 0.0f},
        {"1.5cm", geo::NumberStatus::Invalid, 0.0f},
        {"1,5", geo::NumberStatus::Invalid, 0.0f},
        {"0x10", geo::NumberStatus::Invalid, 0.0f},
        {" 1", geo::NumberStatus::Invalid, 0.0f},
        {"nan", geo::NumberStatus::NonFinite, 0.0f},
        {"-INF", geo::NumberStatus::NonFinite, 0.0f},
        {"+Infinity", geo::NumberStatus::NonFinite, 0.0f},
        {"3.4028236e38", geo::NumberStatus::OutOfRange, 0.0f},
        {"-1e39", geo::NumberStatus::OutOfRange, 0.0f},
        {"1e99999999999999999999", geo::NumberStatus::OutOfRange, 0.0f},
    };
    const std::string sixteen = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
    for (const Row& row : rows) {
        INFO("token '" << row.token << "'");
        float value = 12345.0f;
        const geo::NumberStatus status = geo::parse_number(row.token, value);
        CHECK(status == row.status);
        if (row.status != geo::NumberStatus::Ok) {
            CHECK(value == 12345.0f); // untouched
            // Every model reader refuses it.
            if (row.token[0] != '\0' && row.token[0] != ' ') {
                CHECK_FALSE(
                    geo::parse_3d(header("1", "0") + row.token + " 0 0 0 0 1 0 0\n", "n.3d"));
                CHECK_FALSE(geo::parse_patches("1\n" + sixteen + "\n1\n" + row.token + ", 0, 0\n",
                                               "n.patch"));
                CHECK_FALSE(geo::parse_obj(std::string("v ") + row.token + " 0 0\n", "n.obj"));
            }
            continue;
        }
        CHECK(value == row.value);
        CHECK(std::signbit(value) == std::signbit(row.value));
        // Every model reader reads the same float.
        const auto m3d = geo::parse_3d(header("1", "0") + row.token + " 0 0 0 0 1 0 0\n", "n.3d");
        REQUIRE_MESSAGE(m3d.ok(), (m3d.ok() ? "" : m3d.error().describe()));
        CHECK(std::bit_cast<std::uint32_t>(m3d->positions[0].x) ==
              std::bit_cast<std::uint32_t>(value));
        const auto patch =
            geo::parse_patches("1\n" + sixteen + "\n1\n" + row.token + ", 0, 0\n", "n.patch");
        REQUIRE_MESSAGE(patch.ok(), (patch.ok() ? "" : patch.error().describe()));
        CHECK(std::bit_cast<std::uint32_t>(patch->points[0].x) ==
              std::bit_cast<std::uint32_t>(value));
    }
}

TEST_CASE("input text in messages: escaped, clipped, never copied raw") {
    CHECK(geo::printable("plain") == "plain");
    CHECK(geo::printable("caf\xc3\xa9") == "caf\xc3\xa9");
    CHECK(geo::printable("a\tb\x7f") == "a\\x09b\\x7F");
    CHECK(geo::printable("\xc2\x9b"
                         "31m") == "\\xC2\\x9B31m");                     // C1 control (CSI)
    CHECK(geo::printable("\xc0\xaf") == "\\xC0\\xAF");                   // overlong '/'
    CHECK(geo::printable("\xf4\x90\x80\x80") == "\\xF4\\x90\\x80\\x80"); // beyond U+10FFFF
    CHECK(geo::printable("\xe2\x82") == "\\xE2\\x82");                   // cut sequence
    CHECK(geo::printable(std::string(30, 'a')) == std::string(24, 'a') + "...");
    CHECK(geo::printable(std::string(24, 'a')) == std::string(24, 'a'));
    // 24 characters are 24 code points, however many bytes they take.
    std::string accents;
    for (int i = 0; i < 30; ++i) {
        accents += "\xc3\xa9";
    }
    CHECK(geo::printable(accents) == accents.substr(0, 48) + "...");
    CHECK(geo::printable("/a/b/c/d/e/f/file.3d", 10, geo::Clip::Middle) == "/a/b/...le.3d");
    CHECK(geo::quoted(std::string(10'000'000, 'x')).size() == 24 + 3 + 2);
    CHECK(geo::byte_size_text(812) == "812 bytes");
    CHECK(geo::byte_size_text(1536) == "1.5 KiB");
    CHECK(geo::byte_size_text(std::uint64_t{4} << 30) == "4 GiB");
}

#if defined(__unix__)
TEST_CASE("readers refuse files they cannot read safely: pipes, devices, oversized files") {
    const fs::path dir = scratch("unsafe");
    struct Row {
        const char* name;
        fs::path path;
        bool patch; ///< read with read_patches, else read_model
        std::string message;
    };
    std::vector<Row> rows;
    // A FIFO would block the reader until some writer comes, maybe never.
    if (::mkfifo((dir / "pipe.3d").c_str(), 0600) == 0 &&
        ::mkfifo((dir / "pipe.patch").c_str(), 0600) == 0) {
        rows.push_back(
            {"FIFO model", dir / "pipe.3d", false, "is a named pipe (FIFO), not a regular file"});
        rows.push_back({"FIFO patch set", dir / "pipe.patch", true,
                        "is a named pipe (FIFO), not a regular file"});
    }
    rows.push_back({"device", "/dev/null", false, "is a character device, not a regular file"});
    // Sparse files just above each limit: refused before anything is allocated.
    std::ofstream(dir / "huge.3d") << good_3d;
    fs::resize_file(dir / "huge.3d", geo::max_model_file_bytes + 1);
    rows.push_back({"model over 4 GiB", dir / "huge.3d", false,
                    "the file is 4.0 GiB, more than the 4 GiB limit for this kind of file"});
    std::ofstream(dir / "huge.patch") << "1\n";
    fs::resize_file(dir / "huge.patch", geo::max_patch_file_bytes + 1);
    rows.push_back({"patch set over 64 MiB", dir / "huge.patch", true,
                    "the file is 64.0 MiB, more than the 64 MiB limit for this kind of file"});
    CHECK(rows.size() >= 3);
    for (const Row& row : rows) {
        INFO(row.name);
        std::optional<orrery::Error> failure;
        if (row.patch) {
            const auto r = geo::read_patches(row.path);
            failure = r.ok() ? std::nullopt : std::optional(r.error());
        } else {
            const auto r = geo::read_model(row.path);
            failure = r.ok() ? std::nullopt : std::optional(r.error());
        }
        REQUIRE(failure.has_value());
        const orrery::Error& error = *failure;
        CHECK(error.file == row.path.string());
        CHECK(error.line == 0);
        CHECK(error.message == row.message);
    }
    fs::remove_all(dir);
}
#endif
