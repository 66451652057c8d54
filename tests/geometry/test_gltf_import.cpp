// read_gltf(): glTF 2.0 files in the shapes exporters write (tests/support gltf_fixtures.hpp: a
// Blender-shaped square; the generator's own .glb; gltfpack's quantized output), the node
// hierarchy, index types, the material rule of docs/formats.md, images as paths or bytes, and the
// table of broken files, each an Error naming the file and the JSON element.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <orrery/geometry/model.hpp>
#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>
#include <orrery/testing/files.hpp>
#include <orrery/testing/gltf_fixtures.hpp>

namespace geo = orrery::geometry;
namespace fs = std::filesystem;
using orrery::testing::GltfSquare;
using orrery::testing::scratch_dir;
using orrery::testing::write_text;

namespace {

geo::ModelData read_ok(const fs::path& path) {
    auto model = geo::read_gltf(path);
    REQUIRE_MESSAGE(model.ok(), model.error().describe());
    REQUIRE(geo::validate(*model).ok());
    return std::move(model).value();
}

bool near(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
    return glm::length(a - b) <= eps;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, "fixture has no '" << from << "'");
    return text.replace(at, from.size(), to);
}

} // namespace

TEST_CASE("read_gltf: a Blender-shaped .gltf with a data-URI buffer, u8, u16 and u32 indices") {
    const auto dir = scratch_dir("gltf_import_square");
    for (int type : {5121, 5123, 5125, 0}) {
        CAPTURE(type);
        const fs::path file = dir / ("square" + std::to_string(type) + ".gltf");
        write_text(file, orrery::testing::gltf_square({.index_type = type}));
        const geo::ModelData model = read_ok(file);
        REQUIRE(model.parts.size() == 1);
        REQUIRE(model.mesh.triangle_count() == 2);
        const auto& m = model.mesh;
        // The first triangle's corners, whatever the vertex numbering.
        CHECK(near(m.positions[m.indices[0]], {-1, 0, 1}));
        CHECK(near(m.positions[m.indices[1]], {1, 0, 1}));
        CHECK(near(m.positions[m.indices[2]], {1, 0, -1}));
        CHECK(near(m.normals[m.indices[4]], {0, 1, 0}));
        // glTF's uv (0, 1) at the image's bottom-left is Orrery's (0, 0).
        CHECK(m.uvs[m.indices[0]] == glm::vec2(0, 0));
        CHECK(m.uvs[m.indices[2]] == glm::vec2(1, 1));
    }
}

TEST_CASE("read_gltf: metallic-roughness becomes Blinn-Phong by the documented rule") {
    const auto dir = scratch_dir("gltf_import_material");
    GltfSquare g;
    g.materials = R"([{"name":"Rough metal","emissiveFactor":[0.5,0.25,0],)"
                  R"("pbrMetallicRoughness":{"baseColorFactor":[0.8,0.4,0.2,0.5],)"
                  R"("metallicFactor":0.25,"roughnessFactor":0.5},"alphaMode":"MASK",)"
                  R"("alphaCutoff":0.3}])";
    write_text(dir / "m.gltf", orrery::testing::gltf_square(g));
    const geo::ModelData model = read_ok(dir / "m.gltf");
    const geo::Material& m = model.materials.at(0);
    CHECK(m.name == "Rough metal");
    CHECK(m.defined);
    CHECK(m.linear);
    const glm::vec3 base(0.8f, 0.4f, 0.2f);
    CHECK(near(m.diffuse, base * 0.75f));                                    // base (1 - metallic)
    CHECK(near(m.ambient, base * 0.25f));                                    // base / 4
    CHECK(near(m.specular, glm::mix(glm::vec3(0.04f), base, 0.25f) * 0.5f)); // F0 (1 - roughness)
    CHECK(m.shininess == doctest::Approx(2.0 / std::pow(0.5, 4) - 2.0));     // 2 / r^4 - 2
    CHECK(near(m.emissive, {0.5f, 0.25f, 0.0f}));
    CHECK(m.opacity == doctest::Approx(0.5));
    CHECK(m.alpha_mode == geo::AlphaMode::Mask);
    CHECK(m.alpha_cutoff == doctest::Approx(0.3));
    // A primitive without a material: the course's defaults, left to the XML's <color>.
    write_text(dir / "none.gltf", replaced(orrery::testing::gltf_square(), R"(,"material":0)", ""));
    const geo::ModelData plain = read_ok(dir / "none.gltf");
    CHECK_FALSE(plain.materials.at(0).defined);
    CHECK(plain.materials[0].diffuse == geo::Material{}.diffuse);
}

TEST_CASE("read_gltf: the node hierarchy, TRS and matrix, places every primitive") {
    const auto dir = scratch_dir("gltf_import_nodes");
    GltfSquare g;
    // Root: translate (10, 0, 0); child: rotate 90 degrees about +Z (x, y, z, w), scale 2 (a
    // point (1, 0, 1) goes to (0, 2, 2) then (10, 2, 2)); a second child by its column-major
    // matrix: translate (0, 0, -5). The camera node is ignored with a warning.
    const float h = std::sqrt(0.5f);
    g.nodes = R"([{"name":"Root","children":[1,2],"translation":[10,0,0]},)"
              R"({"name":"Turned","mesh":0,"rotation":[0,0,)" +
              std::to_string(h) + "," + std::to_string(h) +
              R"(],"scale":[2,2,2]},)"
              R"({"name":"Moved","mesh":0,"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,-5,1]},)"
              R"({"name":"Camera","camera":0}])";
    g.scene_nodes = "[0,3]";
    g.extra = R"(,"cameras":[{"type":"perspective","perspective":{"yfov":0.7,"znear":0.1}}])";
    write_text(dir / "nodes.gltf", orrery::testing::gltf_square(g));
    const geo::ModelData model = read_ok(dir / "nodes.gltf");
    REQUIRE(model.parts.size() == 1); // both primitives share material 0: one part
    REQUIRE(model.mesh.triangle_count() == 4);
    const auto& m = model.mesh;
    CHECK(near(m.positions[m.indices[1]], {10, 2, 2}, 1e-4f));
    CHECK(near(m.normals[m.indices[1]], {-1, 0, 0}, 1e-4f)); // +Y turned about +Z
    CHECK(near(m.positions[m.indices[7]], {1, 0, -4}, 1e-4f) == false);
    CHECK(near(m.positions[m.indices[7]], {11, 0, -4}, 1e-4f)); // (1, 0, 1) + (0, 0, -5) + root
    REQUIRE(model.warnings.size() == 1);
    CHECK(model.warnings[0].message.find("camera") != std::string::npos);
}

TEST_CASE("read_gltf: a .glb, and a double-sided material drawn from both sides") {
    const auto dir = scratch_dir("gltf_import_glb");
    GltfSquare g;
    g.materials = R"([{"doubleSided":true,"name":"Leaf"}])";
    const std::string glb = orrery::testing::glb_square(g);
    write_text(dir / "leaf.glb", glb);
    const geo::ModelData model = read_ok(dir / "leaf.glb");
    // The back is two more triangles, facing -Y.
    REQUIRE(model.mesh.triangle_count() == 4);
    const auto& m = model.mesh;
    CHECK(near(m.normals[m.indices[6]], {0, -1, 0}));
    const glm::vec3 a = m.positions[m.indices[6]];
    const glm::vec3 b = m.positions[m.indices[7]];
    const glm::vec3 c = m.positions[m.indices[8]];
    CHECK(glm::cross(b - a, c - a).y < 0.0f); // counter-clockwise seen from below
}

TEST_CASE("read_gltf: images as paths next to the file, as data URIs and as GLB buffer views") {
    const auto dir = scratch_dir("gltf_import_images");
    GltfSquare g;
    g.materials = R"([{"name":"Painted","pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}])";
    g.extra = R"(,"textures":[{"source":0}],"images":[{"uri":"tex/my%20paint.png"}])";
    write_text(dir / "tex/my paint.png", "not decoded here");
    write_text(dir / "external.gltf", orrery::testing::gltf_square(g));
    const geo::ModelData external = read_ok(dir / "external.gltf");
    CHECK(external.materials[0].diffuse_texture.path ==
          (dir / "tex/my paint.png").lexically_normal());
    CHECK(external.materials[0].diffuse_texture.embedded.empty());

    const std::string png = "\x89PNG\r\n\x1a\n fake bytes";
    g.extra = R"(,"textures":[{"source":0}],"images":[{"mimeType":"image/png","uri":)"
              R"("data:image/png;base64,)" +
              orrery::testing::base64(png) + "\"}]";
    write_text(dir / "data_uri.gltf", orrery::testing::gltf_square(g));
    const geo::ModelData data_uri = read_ok(dir / "data_uri.gltf");
    const auto& embedded = data_uri.materials[0].diffuse_texture.embedded;
    CHECK(std::string(reinterpret_cast<const char*>(embedded.data()), embedded.size()) == png);
    CHECK(data_uri.materials[0].diffuse_texture.label == "data_uri.gltf: images[0]");

    g.extra = R"(,"textures":[{"source":0}],"images":[{"mimeType":"image/png","bufferView":4}])";
    write_text(dir / "view.glb", orrery::testing::glb_square(g, png));
    const geo::ModelData view = read_ok(dir / "view.glb");
    CHECK(view.materials[0].diffuse_texture.embedded.size() == png.size());
}

TEST_CASE("read_gltf: the generator's own .glb and .gltf read back") {
    const auto dir = scratch_dir("gltf_import_roundtrip");
    const geo::MeshData sphere = geo::sphere(1.0f, 12, 6);
    for (const char* name : {"sphere.glb", "sphere.gltf"}) {
        CAPTURE(name);
        REQUIRE(geo::write_model(sphere, dir / name).ok());
        const geo::ModelData model = read_ok(dir / name);
        CHECK(model.mesh.positions == sphere.positions); // floats stored exactly
        CHECK(model.mesh.indices == sphere.indices);
        REQUIRE(model.mesh.uvs.size() == sphere.uvs.size());
        for (std::size_t i = 0; i < sphere.uvs.size(); ++i) {
            CHECK(std::abs(model.mesh.uvs[i].y - sphere.uvs[i].y) <= 1e-6f);
        }
    }
}

TEST_CASE("read_gltf: gltfpack's output (quantized attributes, KHR_mesh_quantization) reads") {
    const std::string gltfpack = ORRERY_GLTFPACK;
    if (gltfpack.empty()) {
        MESSAGE("skipped: gltfpack is not installed (Debian: gltfpack)");
        return;
    }
    const auto dir = scratch_dir("gltf_import_gltfpack");
    const geo::MeshData sphere = geo::sphere(2.0f, 24, 12);
    REQUIRE(geo::write_model(sphere, dir / "in.glb").ok());
    const std::string command = gltfpack + " -i " + (dir / "in.glb").string() + " -o " +
                                (dir / "packed.glb").string() + " > " +
                                (dir / "gltfpack.log").string() + " 2>&1";
    REQUIRE(std::system(command.c_str()) == 0);
    const geo::ModelData model = read_ok(dir / "packed.glb");
    CHECK(model.mesh.triangle_count() == sphere.triangle_count());
    // Quantized to 14 bits over the sphere's 4-unit box: every vertex within 1e-3 of the sphere.
    for (const glm::vec3& p : model.mesh.positions) {
        CHECK(std::abs(glm::length(p) - 2.0f) <= 2e-3f);
    }
    for (const glm::vec3& n : model.mesh.normals) {
        CHECK(std::abs(glm::length(n) - 1.0f) <= 1e-4f);
    }
}

TEST_CASE("read_gltf: broken files are Errors naming the file and the JSON element") {
    const auto dir = scratch_dir("gltf_import_bad");
    const std::string good = orrery::testing::gltf_square();
    const std::string glb = orrery::testing::glb_square();
    // The material names texture 0, whose image file is not there.
    std::string missing_image =
        replaced(good, R"("pbrMetallicRoughness":{"baseColorFactor")",
                 R"("pbrMetallicRoughness":{"baseColorTexture":{"index":0},"baseColorFactor")");
    missing_image.insert(missing_image.size() - 1,
                         R"(,"textures":[{"source":0}],"images":[{"uri":"nowhere.png"}])");
    // The first index (byte 128 of the buffer, unsigned short) is 7 of 4 vertices.
    std::string bin = orrery::testing::gltf_square_bin(5123);
    bin[128] = 7;
    const std::string bad_index = orrery::testing::gltf_square_json({}, bin, false);
    // The data URI holds 100 of the 140 bytes byteLength promises.
    std::string truncated = orrery::testing::gltf_square_json({}, bin, false);
    truncated = replaced(truncated, orrery::testing::base64(bin),
                         orrery::testing::base64(bin.substr(0, 100)));
    struct Case {
        const char* name;
        std::string bytes;
        const char* expected; // in the message, after the file name
    };
    const Case cases[] = {
        {"wrong_magic.glb", "glTX" + glb.substr(4), "not a GLB file"},
        {"truncated.glb", glb.substr(0, glb.size() - 40), "truncated GLB: its header says"},
        {"bad_chunk.glb", glb.substr(0, 16) + "JSNO" + glb.substr(20), "not a valid glTF file"},
        {"not_json.gltf", "{\"asset\": {\"version\": \"2.0\"", "not a valid glTF file"},
        {"short_buffer.gltf",
         replaced(good, R"("byteLength":48,"byteOffset":48)",
                  R"("byteLength":480,"byteOffset":48)"),
         "bufferViews[1]"},
        {"accessor_range.gltf",
         replaced(good, R"("count":4,"type":"VEC3"})", R"("count":5,"type":"VEC3"})"),
         "accessors[1]"},
        {"index_range.gltf", bad_index, "accessors[3]"},
        {"truncated_buffer.gltf", truncated, "Failed to decode 'uri'"},
        {"no_accessor.gltf", replaced(good, R"("NORMAL":1)", R"("NORMAL":9)"),
         "meshes[0].primitives[0].attributes.NORMAL"},
        {"missing_image.gltf", missing_image, "images[0]"},
        {"missing_bin.gltf", orrery::testing::gltf_square({.buffer_uri = "gone.bin"}), "gone.bin"},
        {"cycle.gltf",
         orrery::testing::gltf_square({.nodes = R"([{"mesh":0,"children":[1]},{"children":[0]}])"}),
         "nodes[0]: the node hierarchy has a cycle"},
        {"lines_only.gltf", orrery::testing::gltf_square({.mode = R"(,"mode":1)"}), "no triangles"},
        {"draco.gltf",
         replaced(good, R"("scene":0)",
                  R"("extensionsRequired":["KHR_draco_mesh_compression"],"scene":0)"),
         "KHR_draco_mesh_compression"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const std::string& bytes = c.bytes;
        write_text(dir / c.name, bytes);
        const auto model = geo::read_gltf(dir / c.name);
        REQUIRE_FALSE(model.ok());
        const std::string message = model.error().describe();
        CAPTURE(message);
        CHECK(message.find((dir / c.name).string()) == 0);
        CHECK(message.find(c.expected) != std::string::npos);
    }
}
