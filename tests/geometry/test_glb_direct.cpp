// The direct .glb reader (docs/formats.md, "Fast .glb loading") against tinygltf's path: the same
// ModelData, value for value, on the fixture files it takes (the Blender-shaped square in every
// index type, the generator's own .glb, normals that need the unit-length rule); the files it
// declines (images, double-sided materials, transforms, a .gltf) read by tinygltf as before; and
// broken .glb files still Errors naming the file and the JSON element.
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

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

geo::ModelData read(const fs::path& path, geo::GltfReader reader) {
    geo::ModelData out;
    const orrery::Status s = geo::read_gltf_into(path, out, reader);
    REQUIRE_MESSAGE(s.ok(), s.error().describe());
    REQUIRE(geo::validate(out).ok());
    return out;
}

// Both readers give the same ModelData; the direct one took the file.
void same(const fs::path& path) {
    CAPTURE(path.string());
    const geo::ModelData direct = read(path, geo::GltfReader::Direct);
    const geo::ModelData tiny = read(path, geo::GltfReader::Tinygltf);
    CHECK(direct.mesh == tiny.mesh);
    CHECK(direct.materials == tiny.materials);
    CHECK(direct.parts == tiny.parts);
    CHECK(direct.warnings == tiny.warnings);
    CHECK(direct == read(path, geo::GltfReader::Auto));
}

void put_float(std::string& bin, std::size_t at, float v) {
    std::memcpy(bin.data() + at, &v, 4);
}

} // namespace

TEST_CASE("glb direct: the same ModelData as tinygltf on the square in every index type") {
    const auto dir = scratch_dir("glb_direct_square");
    for (int type : {5121, 5123, 5125, 0}) {
        CAPTURE(type);
        const fs::path file = dir / ("square" + std::to_string(type) + ".glb");
        write_text(file, orrery::testing::glb_square({.index_type = type}));
        same(file);
    }
    // Materials of factors only: blended, masked with emission, none at all.
    GltfSquare blend;
    blend.materials = R"([{"name":"Glass","alphaMode":"BLEND","emissiveFactor":[0.5,0.25,1],)"
                      R"("pbrMetallicRoughness":{"baseColorFactor":[0.2,0.4,0.6,0.3],)"
                      R"("metallicFactor":0.25,"roughnessFactor":0.75}}])";
    write_text(dir / "blend.glb", orrery::testing::glb_square(blend));
    same(dir / "blend.glb");
    GltfSquare mask;
    mask.materials = R"([{"alphaMode":"MASK","alphaCutoff":0.3,"doubleSided":false}])";
    write_text(dir / "mask.glb", orrery::testing::glb_square(mask));
    same(dir / "mask.glb");
    const std::string bin = orrery::testing::gltf_square_bin(5123);
    std::string json = orrery::testing::gltf_square_json({}, bin, true);
    json.replace(json.find(R"(,"material":0)"), 13, "");
    write_text(dir / "no_material.glb", orrery::testing::glb_container(json, bin));
    same(dir / "no_material.glb");
    CHECK_FALSE(read(dir / "no_material.glb", geo::GltfReader::Direct).materials[0].defined);
}

TEST_CASE("glb direct: the generator's own .glb, with and without tangents, as tinygltf reads it") {
    const auto dir = scratch_dir("glb_direct_generator");
    // 481 vertices: the four-at-a-time normal loop and its remainder.
    REQUIRE(geo::write_model(geo::sphere(1.0f, 24, 18), dir / "sphere.glb").ok());
    same(dir / "sphere.glb");
    REQUIRE(
        geo::write_model(geo::sphere(1.0f, 7, 5, geo::Tangents::Yes), dir / "tangents.glb").ok());
    same(dir / "tangents.glb");
    REQUIRE(geo::write_model(geo::box(2.0f, 40), dir / "box.glb").ok()); // u32 indices
    same(dir / "box.glb");
}

TEST_CASE("glb direct: normals that are not unit, zero or not finite follow tinygltf's path") {
    const auto dir = scratch_dir("glb_direct_normals");
    for (int type : {5123, 0}) { // 4 vertices, and 6: one SIMD step plus a remainder of 2
        CAPTURE(type);
        std::string bin = orrery::testing::gltf_square_bin(type);
        const std::size_t normals = type == 0 ? 72 : 48;
        put_float(bin, normals + 0, 0.0f); // (0, 0, 0): +Y
        put_float(bin, normals + 4, 0.0f);
        put_float(bin, normals + 12, 3.0f); // (3, 4, 0): (0.6, 0.8, 0)
        put_float(bin, normals + 16, 4.0f);
        put_float(bin, normals + 28, std::numeric_limits<float>::quiet_NaN()); // +Y
        put_float(bin, normals + 36, 1e30f); // length overflows to inf: +Y
        put_float(bin, normals + 40, 1e30f);
        if (type == 0) {
            put_float(bin, normals + 60, 0.1f); // (0.1, 1, 0) in the remainder
        }
        const fs::path file = dir / ("normals" + std::to_string(type) + ".glb");
        write_text(file,
                   orrery::testing::glb_container(
                       orrery::testing::gltf_square_json({.index_type = type}, bin, true), bin));
        same(file);
        const geo::ModelData model = read(file, geo::GltfReader::Direct);
        CHECK(model.mesh.normals[0] == glm::vec3(0, 1, 0));
        CHECK(model.mesh.normals[1].x == doctest::Approx(0.6f));
        CHECK(model.mesh.normals[2] == glm::vec3(0, 1, 0));
        CHECK(model.mesh.normals[3] == glm::vec3(0, 1, 0));
    }
}

TEST_CASE("glb direct: reading into a used ModelData replaces it whole") {
    const auto dir = scratch_dir("glb_direct_reuse");
    REQUIRE(geo::write_model(geo::sphere(1.0f, 24, 18), dir / "large.glb").ok());
    write_text(dir / "small.glb", orrery::testing::glb_square());
    geo::ModelData reused = read(dir / "large.glb", geo::GltfReader::Direct);
    REQUIRE(geo::read_gltf_into(dir / "small.glb", reused).ok());
    CHECK(reused == read(dir / "small.glb", geo::GltfReader::Tinygltf));
    REQUIRE(geo::read_gltf_into(dir / "large.glb", reused).ok());
    CHECK(reused == read(dir / "large.glb", geo::GltfReader::Tinygltf));
}

TEST_CASE("glb direct: files outside its subset are declined and read by tinygltf") {
    const auto dir = scratch_dir("glb_direct_declined");
    GltfSquare two_sided;
    two_sided.materials = R"([{"doubleSided":true,"name":"Leaf"}])";
    GltfSquare moved;
    moved.nodes = R"([{"mesh":0,"translation":[1,2,3]}])";
    GltfSquare lit;
    lit.extra = R"(,"extensionsUsed":["KHR_materials_ior"])";
    const std::pair<const char*, std::string> files[] = {
        {"two_sided.glb", orrery::testing::glb_square(two_sided)},
        {"moved.glb", orrery::testing::glb_square(moved)},
        {"extension.glb", orrery::testing::glb_square(lit)},
        {"square.gltf", orrery::testing::gltf_square()},
    };
    for (const auto& [name, bytes] : files) {
        CAPTURE(name);
        write_text(dir / name, bytes);
        geo::ModelData out;
        const orrery::Status direct = geo::read_gltf_into(dir / name, out, geo::GltfReader::Direct);
        REQUIRE_FALSE(direct.ok());
        CHECK(direct.error().describe().find("not in the direct .glb reader's subset") !=
              std::string::npos);
        CHECK(read(dir / name, geo::GltfReader::Auto) ==
              read(dir / name, geo::GltfReader::Tinygltf));
    }
}

TEST_CASE("glb direct: broken .glb files are Errors naming the file and the JSON element") {
    const auto dir = scratch_dir("glb_direct_bad");
    std::string bad_index = orrery::testing::gltf_square_bin(5123);
    bad_index[128] = 7; // the first index: 7 of 4 vertices
    const std::string json = orrery::testing::gltf_square_json({}, bad_index, true);
    const auto with = [&](const std::string& from, const std::string& to) {
        std::string j = json;
        j.replace(j.find(from), from.size(), to);
        return orrery::testing::glb_container(j, orrery::testing::gltf_square_bin(5123));
    };
    const std::pair<const char*, std::pair<std::string, const char*>> cases[] = {
        {"index_range.glb", {orrery::testing::glb_container(json, bad_index), "accessors[3]"}},
        {"accessor_range.glb",
         {with(R"("count":4,"type":"VEC3"})", R"("count":5,"type":"VEC3"})"), "accessors[1]"}},
        {"short_buffer.glb",
         {with(R"("byteLength":48,"byteOffset":48)", R"("byteLength":480,"byteOffset":48)"),
          "bufferViews[1]"}},
    };
    for (const auto& [name, c] : cases) {
        CAPTURE(name);
        write_text(dir / name, c.first);
        const auto model = geo::read_gltf(dir / name);
        REQUIRE_FALSE(model.ok());
        const std::string message = model.error().describe();
        CAPTURE(message);
        CHECK(message.find((dir / name).string()) == 0);
        CHECK(message.find(c.second) != std::string::npos);
    }
}
