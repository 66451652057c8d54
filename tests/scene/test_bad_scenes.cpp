// Bad scenes: each must be rejected with a message a user can act on, at the right line.
#include <orrery/geometry/input_text.hpp>
#include <orrery/scene/scene.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "helpers.hpp"

using namespace orrery::scene;
namespace fs = std::filesystem;

namespace {

struct BadScene {
    const char* name;
    std::string xml;
    const char* message; ///< a substring the first error's message must contain
    int line;            ///< the first error's line
};

// A world whose camera body is `camera` (line 3 onwards) and whose group is valid.
std::string with_camera(const std::string& camera) {
    return "<world>\n<camera>\n" + camera +
           "</camera>\n<group><models><model file=\"box.3d\"/></models></group>\n</world>\n";
}
const std::string good_camera =
    "<position x=\"5\" y=\"5\" z=\"5\"/>\n<lookAt x=\"0\" y=\"0\" z=\"0\"/>\n";

// scene_text(): line 1 <world>, 2 <window>, 3-6 the camera, then `extra`, then <group> and the
// body. Without extra the first body line is line 8.
std::string body(const std::string& b) {
    return test::scene_text(b);
}
std::string lights(const std::string& l) {
    // <lights> opens on line 7, its first child is on line 8.
    return test::scene_text("<models><model file=\"box.3d\"/></models>\n",
                            "<lights>\n" + l + "</lights>\n");
}
std::string deep_groups(int depth) {
    std::string s = "<world>\n<camera><position x=\"1\" y=\"1\" z=\"1\"/><lookAt x=\"0\" y=\"0\" "
                    "z=\"0\"/></camera>\n";
    for (int i = 0; i < depth; ++i) {
        s += "<group>\n";
    }
    for (int i = 0; i < depth; ++i) {
        s += "</group>\n";
    }
    return s + "</world>\n";
}

std::string two_groups() {
    std::string s = test::scene_text("<models><model file=\"box.3d\"/></models>\n");
    s.insert(s.rfind("</world>"), "<group>\n</group>\n"); // line 10
    return s;
}

// <scale> with `n` attributes a0..a(n-1), on line 9.
std::string many_attributes(int n) {
    std::string e = "<transform>\n<scale";
    for (int i = 0; i < n; ++i) {
        e += " a" + std::to_string(i) + "=\"1\"";
    }
    return body(e + "/>\n</transform>\n");
}

// `n` unknown elements on line 8.
std::string many_elements(int n) {
    std::string e;
    e.reserve(static_cast<std::size_t>(n) * 4 + 1);
    for (int i = 0; i < n; ++i) {
        e += "<x/>";
    }
    return body(e + "\n");
}

std::string model_file(const std::string& file) {
    return body("<models>\n<model file=\"" + file + "\"/>\n</models>\n");
}

std::vector<BadScene> bad_scenes() {
    const std::string model = "<models><model file=\"box.3d\"/></models>\n";
    return {
        {"empty file", "", "the file is empty", 0},
        {"not XML", "this is not xml\n", "does not start with an XML element", 1},
        {"not XML after blank lines", "\n\nplain text", "does not start with an XML element", 3},
        {"unclosed element", "<world>\n<camera>\n</world>\n", "a closing tag does not match", 2},
        {"malformed attribute", "<world>\n<window width=512 height=\"512\"/>\n</world>",
         "malformed attribute", 2},
        {"wrong root", "<scene>\n</scene>\n", "the root element is <scene>, expected <world>", 1},
        {"second root", test::scene_text("") + "<world/>\n", "a second root element", 10},
        {"unknown element with a suggestion", body("<modls>\n</modls>\n"),
         "unknown element <modls> inside <group>; did you mean <models>?", 8},
        {"unknown element, nothing close", body("<banana/>\n"),
         "(expected <transform>, <models> or <group>)", 8},
        {"model directly in a group", body("<model file=\"box.3d\"/>\n"), "did you mean <models>?",
         8},
        {"unknown element in camera",
         with_camera(good_camera + "<positon x=\"1\" y=\"1\" z=\"1\"/>\n"),
         "did you mean <position>?", 5},
        {"unknown attribute with a suggestion",
         body("<transform>\n<rotate ange=\"45\" x=\"0\" y=\"1\" z=\"0\"/>\n</transform>\n"),
         "unknown attribute 'ange' on <rotate>; did you mean 'angle'?", 9},
        {"unknown attribute, nothing close",
         body("<transform>\n<scale x=\"1\" y=\"1\" z=\"1\" colour=\"red\"/>\n</transform>\n"),
         "unknown attribute 'colour' on <scale> (expected 'x', 'y' or 'z')", 9},
        {"same attribute in two cases",
         lights("<light type=\"point\" posx=\"1\" posX=\"2\" posy=\"0\" posz=\"0\"/>\n"),
         "repeats 'posx' (names are case-insensitive)", 8},
        {"missing attribute", body("<transform>\n<translate x=\"1\" y=\"2\"/>\n</transform>\n"),
         "<translate> is missing attribute 'z'", 9},
        {"missing model file attribute", body("<models>\n<model/>\n</models>\n"),
         "<model> is missing attribute 'file'", 9},
        {"non-numeric value",
         body("<transform>\n<scale x=\"abc\" y=\"1\" z=\"1\"/>\n</transform>\n"),
         "attribute 'x' of <scale> must be a number, got 'abc'", 9},
        {"number with trailing junk",
         body("<transform>\n<translate x=\"1.5cm\" y=\"0\" z=\"0\"/>\n</transform>\n"),
         "must be a number, got '1.5cm'", 9},
        {"NaN", body("<transform>\n<translate x=\"NaN\" y=\"0\" z=\"0\"/>\n</transform>\n"),
         "attribute 'x' of <translate> must be a finite number, got 'NaN'", 9},
        {"infinity", body("<transform>\n<translate x=\"0\" y=\"inf\" z=\"0\"/>\n</transform>\n"),
         "must be a finite number, got 'inf'", 9},
        {"too large for a float",
         body("<transform>\n<scale x=\"1e39\" y=\"1\" z=\"1\"/>\n</transform>\n"),
         "is out of the float range, got '1e39'", 9},
        {"empty value", body("<transform>\n<scale x=\"\" y=\"1\" z=\"1\"/>\n</transform>\n"),
         "attribute 'x' of <scale> is empty", 9},
        {"zero rotation axis",
         body("<transform>\n<rotate angle=\"30\" x=\"0\" y=\"0\" z=\"0\"/>\n</transform>\n"),
         "rotation axis (x, y, z) of <rotate> has zero length", 9},
        {"rotate with angle and time",
         body("<transform>\n<rotate angle=\"30\" time=\"2\" x=\"0\" y=\"1\" "
              "z=\"0\"/>\n</transform>\n"),
         "has both 'angle' and 'time'", 9},
        {"rotate with neither",
         body("<transform>\n<rotate x=\"0\" y=\"1\" z=\"0\"/>\n</transform>\n"),
         "<rotate> needs 'angle' (degrees) or 'time'", 9},
        {"zero up vector", with_camera(good_camera + "<up x=\"0\" y=\"0\" z=\"0\"/>\n"),
         "the camera's <up> vector has zero length", 5},
        {"up parallel to the view",
         with_camera("<position x=\"0\" y=\"5\" z=\"0\"/>\n<lookAt x=\"0\" y=\"0\" z=\"0\"/>\n<up "
                     "x=\"0\" y=\"2\" z=\"0\"/>\n"),
         "parallel to the view direction", 5},
        {"up parallel by default",
         with_camera("<position x=\"0\" y=\"-5\" z=\"0\"/>\n<lookAt x=\"0\" y=\"0\" z=\"0\"/>\n"),
         "the camera's default up vector (0, 1, 0) is parallel to the view direction", 2},
        {"lookAt equals position",
         with_camera("<position x=\"1\" y=\"1\" z=\"1\"/>\n<lookAt x=\"1\" y=\"1\" z=\"1\"/>\n"),
         "<lookAt> equals its <position>", 4},
        {"camera without lookAt", with_camera("<position x=\"1\" y=\"1\" z=\"1\"/>\n"),
         "<camera> is missing <lookAt>", 2},
        {"fov zero", with_camera(good_camera + "<projection fov=\"0\" near=\"1\" far=\"100\"/>\n"),
         "fov must be in (0, 180) degrees, got 0", 5},
        {"fov 180", with_camera(good_camera + "<projection fov=\"180\" near=\"1\" far=\"100\"/>\n"),
         "fov must be in (0, 180) degrees, got 180", 5},
        {"near zero",
         with_camera(good_camera + "<projection fov=\"60\" near=\"0\" far=\"100\"/>\n"),
         "near must be > 0, got 0", 5},
        {"near negative",
         with_camera(good_camera + "<projection fov=\"60\" near=\"-1\" far=\"100\"/>\n"),
         "near must be > 0, got -1", 5},
        {"far equal to near",
         with_camera(good_camera + "<projection fov=\"60\" near=\"2\" far=\"2\"/>\n"),
         "far must be greater than near", 5},
        {"timed rotate with time 0",
         body("<transform>\n<rotate time=\"0\" x=\"0\" y=\"1\" z=\"0\"/>\n</transform>\n"),
         "attribute 'time' of <rotate> must be > 0 seconds, got '0'", 9},
        {"timed translate with negative time",
         body("<transform>\n<translate time=\"-4\">\n<point x=\"0\" y=\"0\" z=\"0\"/>\n<point "
              "x=\"1\" y=\"0\" z=\"0\"/>\n<point x=\"1\" y=\"1\" z=\"0\"/>\n<point x=\"0\" y=\"1\" "
              "z=\"0\"/>\n</translate>\n</transform>\n"),
         "attribute 'time' of <translate> must be > 0 seconds, got '-4'", 9},
        {"three curve points",
         body("<transform>\n<translate time=\"4\" align=\"true\">\n<point x=\"0\" y=\"0\" "
              "z=\"0\"/>\n<point x=\"1\" y=\"0\" z=\"0\"/>\n<point x=\"1\" y=\"1\" "
              "z=\"0\"/>\n</translate>\n</transform>\n"),
         "needs at least 4 <point>s for a Catmull-Rom loop, got 3", 9},
        {"align not a boolean",
         body("<transform>\n<translate time=\"4\" align=\"yes\">\n<point x=\"0\" y=\"0\" "
              "z=\"0\"/>\n<point x=\"1\" y=\"0\" z=\"0\"/>\n<point x=\"1\" y=\"1\" "
              "z=\"0\"/>\n<point x=\"0\" y=\"1\" z=\"0\"/>\n</translate>\n</transform>\n"),
         "'align' of <translate> must be true or false, got 'yes'", 9},
        {"timed translate with x",
         body("<transform>\n<translate time=\"4\" x=\"1\">\n</translate>\n</transform>\n"),
         "'x' cannot be combined with 'time'", 9},
        {"point in a static translate",
         body("<transform>\n<translate x=\"0\" y=\"0\" z=\"0\">\n<point x=\"0\" y=\"0\" "
              "z=\"0\"/>\n</translate>\n</transform>\n"),
         "inside a <translate> without 'time'", 10},
        {"colour above 255",
         body("<models>\n<model file=\"box.3d\">\n<color>\n<diffuse R=\"256\" G=\"0\" "
              "B=\"0\"/>\n</color>\n</model>\n</models>\n"),
         "attribute 'R' of <diffuse> must be in [0, 255], got '256'", 11},
        {"colour below 0",
         body("<models>\n<model file=\"box.3d\">\n<color>\n<emissive R=\"0\" G=\"-1\" "
              "B=\"0\"/>\n</color>\n</model>\n</models>\n"),
         "attribute 'G' of <emissive> must be in [0, 255], got '-1'", 11},
        {"shininess above 128",
         body("<models>\n<model file=\"box.3d\">\n<color>\n<shininess "
              "value=\"129\"/>\n</color>\n</model>\n</models>\n"),
         "attribute 'value' of <shininess> must be in [0, 128], got '129'", 11},
        {"missing model file", body("<models>\n<model file=\"missing.3d\"/>\n</models>\n"),
         "model file 'missing.3d' not found", 9},
        {"missing texture file",
         body("<models>\n<model file=\"box.3d\">\n<texture "
              "file=\"nowhere.jpg\"/>\n</model>\n</models>\n"),
         "texture file 'nowhere.jpg' not found", 10},
        {"model path that is a folder", body("<models>\n<model file=\"sub\"/>\n</models>\n"),
         "is not a regular file", 9},
        {"path escaping the scene folder",
         body("<models>\n<model file=\"../box.3d\"/>\n</models>\n"),
         "path '../box.3d' leaves the scene's folder through '..'", 9},
        {"escape hidden behind a subfolder",
         body("<models>\n<model file=\"sub\\..\\..\\box.3d\"/>\n</models>\n"),
         "leaves the scene's folder", 9},
        {"absolute path", body("<models>\n<model file=\"/etc/passwd\"/>\n</models>\n"),
         "absolute path '/etc/passwd' is not allowed", 9},
        {"empty file name", body("<models>\n<model file=\"\"/>\n</models>\n"),
         "the file name is empty", 9},
        {"second camera",
         "<world>\n<camera>\n" + good_camera + "</camera>\n<camera>\n" + good_camera +
             "</camera>\n<group/>\n</world>\n",
         "second <camera> inside <world> (the first is at line 2", 6},
        {"no camera", "<world>\n<group/>\n</world>\n", "<world> has no <camera>", 1},
        {"no group", "<world>\n<camera>\n" + good_camera + "</camera>\n</world>\n",
         "<world> has no <group>", 1},
        {"two top-level groups", two_groups(), "second top-level <group> (the first is at line 7)",
         10},
        {"second transform in a group", body("<transform/>\n<transform/>\n"),
         "second <transform> inside <group>", 9},
        {"window not a whole number",
         "<world>\n<window width=\"512.5\" height=\"512\"/>\n<camera>\n" + good_camera +
             "</camera>\n<group/>\n</world>\n",
         "'width' of <window> must be a whole number of pixels in [1, 16384], got '512.5'", 2},
        {"window of zero pixels",
         "<world>\n<window width=\"512\" height=\"0\"/>\n<camera>\n" + good_camera +
             "</camera>\n<group/>\n</world>\n",
         "'height' of <window> must be a whole number", 2},
        {"unknown light type", lights("<light type=\"spott\" posx=\"0\" posy=\"0\" posz=\"0\"/>\n"),
         "unknown light type 'spott'; did you mean 'spot'?", 8},
        {"light without type", lights("<light posx=\"0\" posy=\"0\" posz=\"0\"/>\n"),
         "<light> is missing attribute 'type'", 8},
        {"cutoff on a point light",
         lights("<light type=\"point\" posx=\"0\" posy=\"0\" posz=\"0\" cutoff=\"10\"/>\n"),
         "attribute 'cutoff' does not apply to a point light", 8},
        {"spot light without cutoff",
         lights("<light type=\"spot\" posx=\"0\" posy=\"1\" posz=\"0\" dirx=\"0\" diry=\"-1\" "
                "dirz=\"0\"/>\n"),
         "<light> is missing attribute 'cutoff'", 8},
        {"spot cutoff above 90",
         lights("<light type=\"spot\" posx=\"0\" posy=\"1\" posz=\"0\" dirx=\"0\" diry=\"-1\" "
                "dirz=\"0\" cutoff=\"95\"/>\n"),
         "'cutoff' of <light> must be in (0, 90] degrees, got '95'", 8},
        {"spot cutoff of zero",
         lights("<light type=\"spot\" posx=\"0\" posy=\"1\" posz=\"0\" dirx=\"0\" diry=\"-1\" "
                "dirz=\"0\" cutOff=\"0\"/>\n"),
         "'cutOff' of <light> must be in (0, 90] degrees, got '0'", 8},
        {"outer cutoff inside the cone",
         lights("<light type=\"spot\" posx=\"0\" posy=\"1\" posz=\"0\" dirx=\"0\" diry=\"-1\" "
                "dirz=\"0\" cutoff=\"20\" outerCutoff=\"10\"/>\n"),
         "'outerCutoff' of <light> must be >= cutoff (20), got '10'", 8},
        {"directional light of zero direction",
         lights("<light type=\"directional\" dirx=\"0\" diry=\"0\" dirz=\"0\"/>\n"),
         "the light's direction (dirx, diry, dirz) has zero length", 8},
        {"negative attenuation",
         lights("<light type=\"point\" posx=\"0\" posy=\"0\" posz=\"0\" linear=\"-1\"/>\n"),
         "attenuation constant, linear and quadratic must be >= 0", 8},
        {"light colour out of range",
         lights("<light type=\"point\" posx=\"0\" posy=\"0\" posz=\"0\">\n<diffuse R=\"300\" "
                "G=\"0\" B=\"0\"/>\n</light>\n"),
         "attribute 'R' of <diffuse> must be in [0, 255], got '300'", 9},
        {"unknown element in lights",
         lights("<lihgt type=\"point\" posx=\"0\" posy=\"0\" posz=\"0\"/>\n"),
         "did you mean <light>?", 8},
        {"nesting beyond the XML parser's limit", deep_groups(120),
         "nested deeper than 100 levels, the XML parser's limit", 100},

        // Hostile input (issue 12). Bounds checked before tinyxml2, whose attribute handling is
        // quadratic (200 000 attributes took over 20 s).
        {"33 attributes on one element", many_attributes(33),
         "<scale> has more than 32 attributes, the limit for one element", 9},
        {"200 000 attributes on one element", many_attributes(200'000),
         "<scale> has more than 32 attributes, the limit for one element", 9},
        {"more than a million elements", many_elements(1'000'000),
         "the file has more than 1 000 000 elements, the limit for a scene file", 8},
        {"a scene over 32 MiB",
         body("<!--" + std::string(std::size_t{33} << 20, ' ') + "-->\n" + model),
         "the scene is 33.0 MiB, more than the 32 MiB limit for a scene file", 0},
        // Characters XML does not allow: tinyxml2 would cut the value at `&#0;`, drop `&#;`,
        // turn `&#xD800;` into invalid UTF-8, or stop reading at a raw NUL.
        {"NUL reference inside a file name", model_file("box.3d&#0;.png"),
         "character reference '&#0;' names a character XML does not allow", 9},
        {"hex NUL reference", model_file("box&#x0;.3d"),
         "character reference '&#x0;' names a character", 9},
        {"surrogate reference", model_file("box&#xD800;.3d"),
         "character reference '&#xD800;' names a character", 9},
        {"reference beyond Unicode", model_file("box&#99999999999999999999;.3d"),
         "character reference '&#99999999999999999999;' names", 9},
        {"empty reference", model_file("box&#;.3d"), "malformed character reference '&#;'", 9},
        {"unterminated reference", model_file("box&#65.3d"), "malformed character reference '&#65'",
         9},
        {"control character reference in a value",
         body("<transform>\n<scale x=\"1&#27;\" y=\"1\" z=\"1\"/>\n</transform>\n"),
         "character reference '&#27;' names a character", 9},
        {"raw control byte in a value", model_file("box\x01.3d"),
         "a control character (byte 0x01) is not allowed in XML", 9},
        {"raw NUL after the document", test::scene_text(model) + std::string(1, '\0') + "<x/>\n",
         "a control character (byte 0x00) is not allowed in XML", 11},
        // Overflow: a clear error, never NaN matrices or a misdiagnosis.
        {"camera at +-3e38",
         with_camera("<position x=\"3e38\" y=\"3e38\" z=\"0\"/>\n<lookAt x=\"-3e38\" "
                     "y=\"-3e38\" z=\"0\"/>\n"),
         "the camera's <position> (3e+38, 3e+38, 0) is beyond ±1e18: camera coordinates that "
         "large overflow the single-precision view matrix",
         3},
        {"up vector of 3e38", with_camera(good_camera + "<up x=\"0\" y=\"3e38\" z=\"0\"/>\n"),
         "the camera's <up> (0, 3e+38, 0) is beyond ±1e18", 5},
        {"view vector underflowing",
         with_camera("<position x=\"0\" y=\"0\" z=\"0\"/>\n<lookAt x=\"1e-30\" y=\"0\" "
                     "z=\"0\"/>\n"),
         "the camera's view matrix underflows single precision", 2},
        {"projection overflowing",
         with_camera(good_camera + "<projection fov=\"60\" near=\"2e38\" far=\"3e38\"/>\n"),
         "<projection> fov 60, near 2e+38 and far 3e+38 overflow the single-precision projection "
         "matrix",
         5},
        // Messages: input is clipped to 24 characters and escaped, never copied whole or raw.
        {"a 10 MB token",
         "<world>\n<window width=\"" + std::string(10'000'000, '9') + "\" height=\"512\"/>\n" +
             "<camera>\n" + good_camera + "</camera>\n<group/>\n</world>\n",
         "'width' of <window> must be a whole number of pixels in [1, 16384], got "
         "'999999999999999999999999...'",
         2},
        {"a 10 MB element name", body("<" + std::string(10'000'000, 'q') + "/>\n"),
         "unknown element <qqqqqqqqqqqqqqqqqqqqqqqq...> inside <group>", 8},
        {"a 10 MB file name", model_file(std::string(10'000'000, 'f')),
         "is 10 000 000 bytes long, more than the 4096 a path may have", 9},
        {"invalid UTF-8 in an element name", body("<mod\xffls/>\n"),
         "unknown element <mod\\xFFls> inside <group>", 8},
        {"terminal escape in a value",
         body("<transform>\n<scale x=\"\x1b[31m\" y=\"1\" z=\"1\"/>\n</transform>\n"),
         "a control character (byte 0x1B) is not allowed in XML", 9},
        {"C1 control and invalid UTF-8 in a value",
         body("<transform>\n<scale x=\"\xc2\x9b\xfe\" y=\"1\" z=\"1\"/>\n</transform>\n"),
         "attribute 'x' of <scale> must be a number, got '\\xC2\\x9B\\xFE'", 9},
    };
}

} // namespace

TEST_CASE("bad scenes: each is rejected with its message at its line") {
    const fs::path dir = test::scratch_dir("bad-scenes");
    test::touch(dir / "box.3d");
    fs::create_directories(dir / "sub");
    const std::vector<BadScene> table = bad_scenes();
    REQUIRE(table.size() >= 30);
    for (const BadScene& b : table) {
        const std::string name = b.name;
        CAPTURE(name);
        CAPTURE(b.xml);
        const LoadReport report = parse_scene(b.xml, dir / "bad.xml");
        REQUIRE_FALSE(report.ok());
        CHECK_FALSE(report.scene.has_value());
        const orrery::Error& first = report.errors.front();
        CHECK(first.file == (dir / "bad.xml").string());
        INFO("got: " << first.describe().substr(0, 1000));
        CHECK(first.message.find(b.message) != std::string::npos);
        CHECK(first.line == b.line);
        // No message echoes the input whole or copies raw bytes (paths are shown up to 255
        // characters; the scratch folder's path is in some).
        for (const orrery::Error& e : report.errors) {
            CHECK(e.message.size() < 1200);
            CHECK(orrery::geometry::printable(e.message, e.message.size()) == e.message);
        }
    }
}

TEST_CASE("bad scenes: several problems are all reported, in document order") {
    const fs::path dir = test::scratch_dir("bad-scenes-many");
    test::touch(dir / "box.3d");
    const std::string xml = test::scene_text("<models>\n"
                                             "<model file=\"a.3d\"/>\n"   // line 9
                                             "<model file=\"box.3d\"/>\n" // line 10
                                             "<model file=\"b.3d\"/>\n"   // line 11
                                             "<model file=\"a.3d\"/>\n"   // line 12: same file
                                             "</models>\n"
                                             "<transform>\n"
                                             "<scale x=\"q\" y=\"1\" z=\"1\"/>\n" // line 15
                                             "</transform>\n");
    const LoadReport report = parse_scene(xml, dir / "many.xml");
    REQUIRE(report.errors.size() == 3);
    CHECK(report.errors[0].line == 9);
    CHECK(report.errors[0].message.find("'a.3d' not found") != std::string::npos);
    CHECK(report.errors[1].line == 11);
    CHECK(report.errors[1].message.find("'b.3d' not found") != std::string::npos);
    CHECK(report.errors[2].line == 15);
    const auto first = load_scene(dir / "nonexistent.xml");
    REQUIRE_FALSE(first.ok());
    CHECK(first.error().message == "cannot read the scene: no such file");
}

TEST_CASE("bad scenes: at most 10 problems are listed, then how many more") {
    const fs::path dir = test::scratch_dir("bad-scenes-capped");
    // A million unknown elements printed a million lines.
    const LoadReport flood = parse_scene(many_elements(999'000), dir / "flood.xml");
    REQUIRE(flood.errors.size() == orrery::scene::max_reported_errors + 1);
    for (std::size_t i = 0; i < orrery::scene::max_reported_errors; ++i) {
        CHECK(flood.errors[i].line == 8);
        CHECK(flood.errors[i].message.find("unknown element <x> inside <group>") == 0);
    }
    CHECK(flood.errors.back().message == "... and 998 990 more errors");
    CHECK(flood.errors.back().line == 0);
    CHECK(flood.errors.back().file == (dir / "flood.xml").string());
    // The problems kept are those earliest in the file, whenever they were found: "no camera"
    // (line 1) is found last, after the unknown elements on lines 3 to 22.
    std::string xml = "<world>\n<group>\n";
    for (int i = 0; i < 20; ++i) {
        xml += "<banana/>\n";
    }
    xml += "</group>\n</world>\n";
    const LoadReport early = parse_scene(xml, dir / "early.xml");
    REQUIRE(early.errors.size() == 11);
    CHECK(early.errors[0].line == 1);
    CHECK(early.errors[0].message == "<world> has no <camera>");
    for (int i = 1; i < 10; ++i) {
        CHECK(early.errors[static_cast<std::size_t>(i)].line == i + 2);
    }
    CHECK(early.errors[10].message == "... and 11 more errors");
    // Ten problems exactly: no summary line.
    std::string ten = "<world>\n<camera>\n" + good_camera + "</camera>\n<group>\n";
    for (int i = 0; i < 10; ++i) {
        ten += "<banana/>\n";
    }
    ten += "</group>\n</world>\n";
    const LoadReport exact = parse_scene(ten, dir / "ten.xml");
    REQUIRE(exact.errors.size() == 10);
    CHECK(exact.errors.back().message.find("unknown element <banana>") == 0);
}

TEST_CASE("did-you-mean: edit distance") {
    CHECK(edit_distance("camera", "camera") == 0);
    CHECK(edit_distance("camra", "camera") == 1);
    CHECK(edit_distance("LOOKAT", "lookAt") == 0);
    CHECK(edit_distance("kitten", "sitting") == 3);
    CHECK(edit_distance("", "abc") == 3);
}
