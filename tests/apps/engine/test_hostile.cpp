// Hostile input to the engine (issue 12), one table row per input, grouped by the seven
// classes: crashes, hangs, output safety, bad input accepted, --check versus --headless, messages
// and memory. None of these rows renders a frame (they end before, or are --check / --inspect), so
// they need no GL; the rows that must render are in test_hostile_gl.cpp.
#include "hostile_table.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <stb_image_write.h>
#include <sys/stat.h>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

#include <orrery/testing/files.hpp>

namespace {

namespace fs = std::filesystem;
namespace test = orrery::testing;
using orrery::hostile::Row;

const std::string engine = ORRERY_PROGRAM_ENGINE;

std::string scene_with_camera(const std::string& camera, const std::string& group_body) {
    return "<world>\n<window width=\"64\" height=\"64\"/>\n<camera>" + camera +
           "</camera>\n<group>" + group_body + "</group>\n</world>\n";
}

std::string model(const std::string& file, const std::string& inside = "") {
    return "<models><model file=\"" + file + "\">" + inside + "</model></models>\n";
}

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::string*>(context);
    out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

// A 64 x 64 picture with some detail, as PNG or JPEG (stb_image_write, another encoder than ours).
std::string encoded(bool jpeg) {
    std::vector<unsigned char> rgb(64 * 64 * 3);
    for (std::size_t i = 0; i < rgb.size(); ++i) {
        rgb[i] = static_cast<unsigned char>((i * 37) % 251);
    }
    std::string out;
    if (jpeg) {
        stbi_write_jpg_to_func(append_bytes, &out, 64, 64, 3, rgb.data(), 90);
    } else {
        stbi_write_png_to_func(append_bytes, &out, 64, 64, 3, rgb.data(), 64 * 3);
    }
    return out;
}

// The scratch folder every row runs in, with the files the rows name.
// `name`: a folder of the test case's own (ctest runs the cases in parallel processes).
fs::path make_inputs(const std::string& name) {
    const fs::path dir = test::scratch_dir(name);
    REQUIRE(orrery::geometry::write_model(orrery::geometry::box(1.0F, 1), dir / "box.3d").ok());
    test::write_text(dir / "good.xml", test::scene_text(model("box.3d")));

    // 1. Crashes: a huge model (a sparse 5 GiB file with a valid header).
    test::write_text(dir / "huge.3d", "orrery-3d 1\nvertices 3\ntriangles 1\n");
    fs::resize_file(dir / "huge.3d", std::uintmax_t{5} << 30);
    test::write_text(dir / "huge.xml", test::scene_text(model("huge.3d")));

    // 2. Hangs: 200 000 distinct attributes on one element; FIFOs where files are read.
    std::string attributes;
    for (int i = 0; i < 200000; ++i) {
        attributes += " a" + std::to_string(i) + "=\"1\"";
    }
    test::write_text(dir / "attributes.xml", test::scene_text("<models><model file=\"box.3d\"" +
                                                              attributes + "/></models>\n"));
    REQUIRE(::mkfifo((dir / "fifo.xml").c_str(), 0600) == 0);
    REQUIRE(::mkfifo((dir / "fifo.3d").c_str(), 0600) == 0);
    REQUIRE(::mkfifo((dir / "fifo.png").c_str(), 0600) == 0);
    test::write_text(dir / "fifo_model.xml", test::scene_text(model("fifo.3d")));
    test::write_text(dir / "fifo_texture.xml",
                     test::scene_text(model("box.3d", "<texture file=\"fifo.png\"/>")));

    // 3. Output safety: a FIFO as the output; a sequence whose later frames have no folder.
    REQUIRE(::mkfifo((dir / "out.png").c_str(), 0600) == 0);
    fs::create_directory(dir / "take_0");

    // 4. Bad input accepted.
    test::write_text(dir / "empty.obj", "");
    test::write_text(dir / "no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    test::write_text(dir / "empty_obj.xml", test::scene_text(model("empty.obj")));
    test::write_text(dir / "no_faces.xml", test::scene_text(model("no_faces.obj")));
    test::write_text(dir / "camera_3e38.xml",
                     scene_with_camera("<position x=\"3e38\" y=\"3e38\" z=\"0\"/>"
                                       "<lookAt x=\"-3e38\" y=\"-3e38\" z=\"0\"/>",
                                       model("box.3d")));
    // Each translation alone is fine; together they pass the bound (and at 3e38 each, the float
    // matrix overflows to inf: a NaN view of the model).
    test::write_text(dir / "far_translate.xml",
                     test::scene_text("<transform><translate x=\"6e17\" y=\"0\" z=\"0\"/>"
                                      "</transform><group><transform><translate x=\"6e17\" "
                                      "y=\"0\" z=\"0\"/></transform>" +
                                      model("box.3d") + "</group>\n"));
    test::write_text(dir / "huge_scale.xml",
                     test::scene_text("<transform><scale x=\"1e20\" y=\"1\" z=\"1\"/>"
                                      "<translate x=\"1e20\" y=\"0\" z=\"0\"/></transform>" +
                                      model("box.3d")));
    test::write_text(dir / "axis_3e38.xml",
                     test::scene_text("<transform><rotate angle=\"10\" x=\"3e38\" y=\"3e38\" "
                                      "z=\"3e38\"/></transform>" +
                                      model("box.3d")));
    test::write_text(dir / "light_3e38.xml",
                     test::scene_text(model("box.3d"),
                                      "<lights><light type=\"directional\" dirx=\"3e38\" "
                                      "diry=\"3e38\" dirz=\"3e38\"/></lights>\n"));
    test::write_text(dir / "light_far.xml",
                     test::scene_text(model("box.3d"), "<lights><light type=\"point\" "
                                                       "posx=\"3e38\" posy=\"0\" posz=\"0\"/>"
                                                       "</lights>\n"));
    test::write_text(dir / "nul_reference.xml", test::scene_text(model("bo&#0;x.3d")));
    test::write_text(dir / "plus_minus.xml",
                     test::scene_text("<transform><translate x=\"+-1\" y=\"0\" z=\"0\"/>"
                                      "</transform>" +
                                      model("box.3d")));
    test::write_text(dir / "plus_minus.3d", "orrery-3d 1\nvertices 3\ntriangles 1\n"
                                            "layout position normal uv\n"
                                            "+-1 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n"
                                            "0 1 0 0 0 1 0 1\n0 1 2\n");
    test::write_text(dir / "plus_minus.obj", "v +-1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    test::write_text(dir / "plus_minus_3d.xml", test::scene_text(model("plus_minus.3d")));
    test::write_text(dir / "plus_minus_obj.xml", test::scene_text(model("plus_minus.obj")));
    test::write_text(
        dir / "tiny.xml",
        test::scene_text("<transform><translate x=\"1e-50\" y=\"0\" z=\"0\"/>"
                         "</transform>"
                         "<models><model file=\"tiny.3d\"/><model file=\"tiny.obj\"/></models>\n"));
    test::write_text(dir / "tiny.3d", "orrery-3d 1\nvertices 3\ntriangles 1\n"
                                      "layout position normal uv\n"
                                      "1e-50 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n"
                                      "0 1 0 0 0 1 0 1\n0 1 2\n");
    test::write_text(dir / "tiny.obj", "v 1e-50 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");

    // 5. --check must mean "this will render": truncated textures, too many lights.
    const std::string png = encoded(false);
    const std::string jpeg = encoded(true);
    REQUIRE(png.size() > 200);
    REQUIRE(jpeg.size() > 200);
    test::write_text(dir / "cut.png", png.substr(0, png.size() / 2));
    test::write_text(dir / "cut.jpg", jpeg.substr(0, jpeg.size() / 2));
    test::write_text(dir / "cut_png.xml",
                     test::scene_text(model("box.3d", "<texture file=\"cut.png\"/>")));
    test::write_text(dir / "cut_jpg.xml",
                     test::scene_text(model("box.3d", "<texture file=\"cut.jpg\"/>")));
    std::string lights = "<lights>";
    for (int i = 0; i < 17; ++i) {
        lights += "<light type=\"point\" posx=\"0\" posy=\"3\" posz=\"0\"/>";
    }
    test::write_text(dir / "lights.xml", test::scene_text(model("box.3d"), lights + "</lights>\n"));

    // 6. Messages.
    test::write_text(dir / "up_overflow.xml",
                     scene_with_camera("<position x=\"0\" y=\"3e38\" z=\"0\"/>"
                                       "<lookAt x=\"0\" y=\"-3e38\" z=\"0\"/>",
                                       model("box.3d")));
    test::write_text(dir / "token.xml", "<world><window width=\"" + std::string(10'000'000, '7') +
                                            "\" height=\"64\"/></world>\n");
    std::string unknown = "<world>";
    for (int i = 0; i < 100000; ++i) {
        unknown += "<foo/>";
    }
    test::write_text(dir / "unknown.xml", unknown + "</world>\n");
    // A PNG header of 100 000 x 100 000 pixels: stb_image itself calls it "too large" and then
    // reports the last format it tried.
    const unsigned char ihdr[] = {0x89, 'P',  'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0,    0, 0,
                                  0x0d, 'I',  'H', 'D', 'R',  0,    1,    0x86, 0xa0, 0, 1,
                                  0x86, 0xa0, 8,   2,   0,    0,    0,    0,    0,    0, 0};
    test::write_text(dir / "wide.png",
                     std::string(reinterpret_cast<const char*>(ihdr), sizeof ihdr));
    test::write_text(dir / "wide_png.xml",
                     test::scene_text(model("box.3d", "<texture file=\"wide.png\"/>")));
    test::write_text(dir / "bad_utf8.obj", "v \xff\xfe\x1b[1m 0 0\n");
    test::write_text(dir / "bad_utf8.xml", test::scene_text(model("bad_utf8.obj")));
    return dir;
}

void run_rows(const std::string& folder, const std::vector<Row>& rows) {
    const fs::path dir = make_inputs(folder);
    for (const Row& row : rows) {
        orrery::hostile::run_row(engine, row, dir);
    }
}

} // namespace

TEST_CASE("engine: hostile input, class 1: crashes") {
    run_rows("hostile-1",
             {
                 {"a 5 GiB model with a valid header",
                  {"@/huge.xml", "--check"},
                  2,
                  {"huge.xml:8: error: cannot load model 'huge.3d': ",
                   "the file is 5 GiB, more than the 4 GiB limit"}},
                 {"an absurd field width in the output pattern",
                  {"@/good.xml", "--headless", "-o", "@/o_%04294967296d.png", "--frames", "2"},
                  2,
                  {"engine: error: -o: a sequence of frames needs exactly one %d or %0Nd (N <= 12)",
                   "the width is too large"}},
                 {"--fps nan with one frame (passed the range check, then failed a precondition)",
                  {"@/good.xml", "--headless", "-o", "@/nan.png", "--fps", "nan"},
                  2,
                  {"engine: error: --fps: must be a number in [1e-06, 1000000], got 'nan'"},
                  1,
                  {},
                  {"nan.png"}},
             });
}

TEST_CASE("engine: hostile input, class 2: hangs and quadratic time") {
    run_rows(
        "hostile-2",
        {
            {"one element with 200 000 distinct attributes",
             {"@/attributes.xml", "--check"},
             2,
             {"attributes.xml:8: error: <model> has more than 32 attributes, the limit for one "
              "element"}},
            {"a FIFO as the scene", {"@/fifo.xml", "--check"}, 2, {"fifo.xml: error: ", "regular"}},
            {"a FIFO as a model",
             {"@/fifo_model.xml", "--check"},
             2,
             {"fifo_model.xml:8: error: model file 'fifo.3d' is not a regular file"}},
            {"a FIFO as a texture",
             {"@/fifo_texture.xml", "--check"},
             2,
             {"fifo_texture.xml:8: error: texture file 'fifo.png' is not a regular file"}},
        });
}

TEST_CASE("engine: hostile input, class 3: output safety") {
    run_rows(
        "hostile-3",
        {
            {"a FIFO as the output picture",
             {"@/good.xml", "--headless", "-o", "@/out.png"},
             2,
             {"out.png: error: cannot write: it exists and is not a regular file"}},
            {"a device as the output picture",
             {"@/good.xml", "--headless", "-o", "/dev/null"},
             2,
             {"/dev/null: error: cannot write: it exists and is not a regular file"}},
            {"a sequence whose second frame has no folder: refused before the first is rendered",
             {"@/good.xml", "--headless", "-o", "@/take_%d/frame.png", "--frames", "3"},
             2,
             {"take_1/frame.png: error: output folder '@/take_1' does not exist"},
             1,
             {},
             {"take_0/frame.png"}},
            {"an output folder that takes no files: refused before rendering, with the folder's "
             "reason",
             {"@/good.xml", "--headless", "-o", "/proc/x.png"},
             2,
             {"/proc/x.png: error: cannot write: cannot create a file in folder '/proc': "}},
        });
}

TEST_CASE("engine: hostile input, class 4: bad input accepted") {
    run_rows(
        "hostile-4",
        {
            {"an empty OBJ",
             {"@/empty_obj.xml", "--check"},
             2,
             {"empty_obj.xml:8: error: cannot load model 'empty.obj': ",
              "empty.obj:1: empty OBJ file: no vertices and no faces"}},
            {"an OBJ with vertices and no faces",
             {"@/no_faces.xml", "--check"},
             2,
             {"no_faces.obj:3: no faces: 3 vertices but no 'f' statement"}},
            {"--fps nan for a sequence",
             {"@/good.xml", "--headless", "-o", "@/f_%d.png", "--frames", "2", "--fps", "nan"},
             2,
             {"engine: error: --fps: must be a number in [1e-06, 1000000], got 'nan'"}},
            {"--time with a hexadecimal number (not the number rule)",
             {"@/good.xml", "--inspect", "--time", "0x10"},
             2,
             {"engine: error: --time: must be a number in", "got '0x10'"}},
            {"--frames 2.5",
             {"@/good.xml", "--headless", "-o", "@/f_%d.png", "--frames", "2.5"},
             2,
             {"engine: error: --frames: must be a whole number in [1, 1000000], got '2.5'"}},
            {"a camera at ±3e38",
             {"@/camera_3e38.xml", "--inspect"},
             2,
             {"camera_3e38.xml:3: error: the camera's <position> (3e+38, 3e+38, 0) is beyond "
              "±1e18"},
             2},
            {"translations that add up beyond the float range (a NaN world matrix)",
             {"@/far_translate.xml", "--inspect"},
             2,
             {"far_translate.xml:8: error: this <group>'s transforms, with those of the groups "
              "around "
              "it, scale its models by up to 1 and move them up to 1.2e+18 from the origin, beyond "
              "±1e+18"}},
            {"a scale times a translation beyond the float range",
             {"@/huge_scale.xml", "--inspect"},
             2,
             {"huge_scale.xml:7: error: ",
              "scale its models by up to 1e+20 and move them up to 1e+40"}},
            {"a rotation axis of 3e38 is normalised, not overflowed",
             {"@/axis_3e38.xml", "--inspect"},
             0,
             {},
             0,
             // 10 degrees about (1, 1, 1) / sqrt(3): cos 10° + (1 - cos 10°) / 3 = 0.9898718.
             {"\"world\": [0.9898718, 0.105319925, -0.09519174, 0,"}},
            {"a light direction of 3e38 is normalised, not [0, 0, 0]",
             {"@/light_3e38.xml", "--inspect"},
             0,
             {},
             0,
             {"\"direction\": [0.57735026, 0.57735026, 0.57735026]"}},
            {"a point light at 3e38 (its view-space position and distances overflow)",
             {"@/light_far.xml", "--check"},
             2,
             {"light_far.xml:7: error: the light's position (3e+38, 0, 0) is beyond ±1e+18"}},
            {"&#0; inside a file name",
             {"@/nul_reference.xml", "--check"},
             2,
             {"nul_reference.xml:8: error: character reference '&#0;' names a character XML does "
              "not allow"}},
            {"+-1 in XML",
             {"@/plus_minus.xml", "--check"},
             2,
             {"plus_minus.xml:8: error: attribute 'x' of <translate> must be a number, got '+-1'"}},
            {"+-1 in a .3d model",
             {"@/plus_minus_3d.xml", "--check"},
             2,
             {"plus_minus.3d:5: ", "got '+-1'"}},
            {"+-1 in an OBJ model",
             {"@/plus_minus_obj.xml", "--check"},
             2,
             {"plus_minus.obj:1: 'v': expected a number, got '+-1'"}},
            {"1e-50 rounds to zero in XML, .3d and OBJ alike (one rule)",
             {"@/tiny.xml", "--check"},
             0},
        });
}

TEST_CASE("engine: hostile input, class 5: --check means it will render") {
    run_rows("hostile-5",
             {
                 {"a truncated PNG texture",
                  {"@/cut_png.xml", "--check"},
                  2,
                  {"cut_png.xml:8: error: texture 'cut.png': ", "truncated PNG"}},
                 {"a truncated JPEG texture",
                  {"@/cut_jpg.xml", "--check"},
                  2,
                  {"cut_jpg.xml:8: error: texture 'cut.jpg': "}},
                 {"more point lights than the renderer draws",
                  {"@/lights.xml", "--check"},
                  2,
                  {"lights.xml:7: error: more than 16 point lights: the renderer draws at most 16 "
                   "of each "
                   "kind"}},
             });
}

TEST_CASE("engine: hostile input, class 6: messages") {
    run_rows(
        "hostile-6",
        {
            {"an overflowing camera is not called 'up parallel to the view'",
             {"@/up_overflow.xml", "--check"},
             2,
             {"up_overflow.xml:3: error: the camera's <position> (0, 3e+38, 0) is beyond ±1e18"},
             2},
            {"a 10 MB token is clipped",
             {"@/token.xml", "--check"},
             2,
             {"token.xml:1: error: attribute 'width' of <window> must be a whole number of pixels "
              "in "
              "[1, 16384], got '777777777777777777777777...'"},
             3},
            {"100 000 unknown elements print ten lines and a count",
             {"@/unknown.xml", "--check"},
             2,
             {"unknown.xml:1: error: unknown element <foo> inside <world>",
              "unknown.xml: error: ... and 99 992 more errors"},
             11},
            {"an unknown option: one line with the engine's prefix",
             {"@/good.xml", "--frobnicate"},
             2,
             {"engine: error: The following argument was not expected: --frobnicate (see engine "
              "--help)"}},
            {"an argument with invalid UTF-8 and an escape sequence is escaped",
             {"@/good.xml", "--inspect", "--time", "\xff\x1b[1m"},
             2,
             {"engine: error: --time: must be a number in", "got '\\xFF\\x1B[1m'"}},
            {"a PNG too large to decode is named as such",
             {"@/wide_png.xml", "--check"},
             2,
             {"wide_png.xml:8: error: texture 'wide.png': ",
              "image is 100000x100000; at most 16384 pixels a side are supported"}},
            {"invalid UTF-8 from a model is escaped",
             {"@/bad_utf8.xml", "--check"},
             2,
             {"bad_utf8.obj:1: 'v': expected a number, got '\\xFF\\xFE\\x1B[1m'"}},
        });
}

TEST_CASE("engine: hostile input, class 7: memory (under an address-space limit)") {
    const fs::path dir = test::scratch_dir("hostile-memory");
    test::write_text(dir / "good.xml", test::scene_text(""));
    // A model within the 4 GiB file limit that the process cannot hold (sparse: no disk used).
    test::write_text(dir / "big.obj", "v 0 0 0\n");
    fs::resize_file(dir / "big.obj", std::uintmax_t{3} << 30);
    test::write_text(dir / "big.xml",
                     test::scene_text("<models><model file=\"big.obj\"/></models>\n"));
    constexpr long limit_kib = 2'000'000;
    if (!orrery::hostile::starts_under_ulimit(engine, limit_kib)) {
        MESSAGE("skipped: the engine does not start under ulimit -v (a sanitizer build)");
        return;
    }
    const std::string ulimit = "ulimit -v " + std::to_string(limit_kib) + ";";
    const std::vector<Row> rows = {
        {"--size 16384x16384 that does not fit names memory, before any allocation",
         {"@/good.xml", "--headless", "-o", "@/big.png", "--size", "16384x16384"},
         2,
         {"engine: error: --size 16384x16384: rendering a picture that large needs about 10.0 GiB "
          "of memory, more than the ",
          "that the address-space limit (ulimit -v) leaves this process"},
         1,
         {},
         {"big.png"},
         ulimit},
        {"a 3 GiB model the process cannot hold",
         {"@/big.xml", "--check"},
         2,
         {"big.xml:8: error: cannot load model 'big.obj': ",
          "big.obj: the file is 3 GiB: out of memory reading it (see ulimit -v)"},
         1,
         {},
         {},
         ulimit},
    };
    for (const Row& row : rows) {
        orrery::hostile::run_row(engine, row, dir);
    }
}
