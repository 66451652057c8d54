// glTF 2.0 export: the exact bytes of the smallest case, the GLB container, the .gltf data URI,
// index types, JSON escaping, and refusals (nothing written). The semantic round trip through an
// independent reader is test_gltf_reader.cpp (tinygltf), the command line's gltfpack_test.sh.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

#include "scratch_files.hpp"

namespace geo = orrery::geometry;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    return orrery::test::scratch("gltf", name);
}
using orrery::test::slurp;

std::uint32_t u32_at(const std::string& s, std::size_t offset) {
    REQUIRE(offset + 4 <= s.size());
    const auto b = [&](std::size_t k) {
        return std::uint32_t{static_cast<unsigned char>(s[offset + k])};
    };
    return b(0) | b(1) << 8 | b(2) << 16 | b(3) << 24; // little-endian, whatever the host
}

float f32_at(const std::string& s, std::size_t offset) {
    const std::uint32_t bits = u32_at(s, offset);
    float f = 0;
    std::memcpy(&f, &bits, 4);
    return f;
}

struct Glb {
    std::string json;
    std::string bin;
};

// Splits a GLB into its two chunks, checking the container on the way.
Glb split(const std::string& glb) {
    REQUIRE(glb.size() >= 28);
    CHECK(glb.substr(0, 4) == "glTF");
    CHECK(u32_at(glb, 4) == 2);
    CHECK(u32_at(glb, 8) == glb.size());
    const std::uint32_t json_length = u32_at(glb, 12);
    CHECK(json_length % 4 == 0);
    CHECK(glb.substr(16, 4) == "JSON");
    const std::size_t bin_at = 20 + json_length;
    const std::uint32_t bin_length = u32_at(glb, bin_at);
    CHECK(bin_length % 4 == 0);
    CHECK(glb.substr(bin_at + 4, 4) == std::string("BIN\0", 4));
    CHECK(bin_at + 8 + bin_length == glb.size());
    return {glb.substr(20, json_length), glb.substr(bin_at + 8, bin_length)};
}

std::string unbase64(std::string_view text) {
    std::string out;
    std::uint32_t acc = 0;
    int bits = 0;
    for (const char c : text) {
        int v = -1;
        if (c >= 'A' && c <= 'Z') {
            v = c - 'A';
        } else if (c >= 'a' && c <= 'z') {
            v = c - 'a' + 26;
        } else if (c >= '0' && c <= '9') {
            v = c - '0' + 52;
        } else if (c == '+') {
            v = 62;
        } else if (c == '/') {
            v = 63;
        } else {
            break; // '=' padding
        }
        acc = acc << 6 | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out += static_cast<char>((acc >> bits) & 0xff);
        }
    }
    return out;
}

geo::MeshData triangle() {
    geo::MeshData m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    m.uvs = {{0, 0}, {1, 0}, {0, 1}};
    m.indices = {0, 1, 2};
    return m;
}

} // namespace

TEST_CASE("glTF: model_format chooses by extension, any case") {
    CHECK(geo::model_format("a/b.glb") == geo::ModelFormat::Glb);
    CHECK(geo::model_format("B.GLB") == geo::ModelFormat::Glb);
    CHECK(geo::model_format("x.gltf") == geo::ModelFormat::Gltf);
    CHECK(geo::model_format("x.GlTf") == geo::ModelFormat::Gltf);
    CHECK(geo::model_format("x.obj") == geo::ModelFormat::Obj);
    CHECK(geo::model_format("x.3d") == geo::ModelFormat::Orrery3d);
    CHECK(geo::model_format("glb") == geo::ModelFormat::Orrery3d); // a name, not an extension
}

TEST_CASE("GLB of one triangle: every byte of the container, the JSON and the buffer") {
    const std::string glb = geo::format_glb(triangle(), {.name = "tri", .generator = "test"});
    const Glb parts = split(glb);
    const std::string expected_json =
        R"({"asset":{"version":"2.0","generator":"test"},"scene":0,"scenes":[{"nodes":[0]}],)"
        R"("nodes":[{"name":"tri","mesh":0}],"meshes":[{"name":"tri","primitives":[{"attributes":)"
        R"({"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3,"material":0,"mode":4}]}],)"
        R"("materials":[{"name":"default","pbrMetallicRoughness":{"baseColorFactor":)"
        R"([0.784313738,0.784313738,0.784313738,1],"metallicFactor":0,"roughnessFactor":0.5}}],)"
        R"("buffers":[{"byteLength":104}],"bufferViews":[)"
        R"({"buffer":0,"byteOffset":0,"byteLength":36,"byteStride":12,"target":34962},)"
        R"({"buffer":0,"byteOffset":36,"byteLength":36,"byteStride":12,"target":34962},)"
        R"({"buffer":0,"byteOffset":72,"byteLength":24,"byteStride":8,"target":34962},)"
        R"({"buffer":0,"byteOffset":96,"byteLength":6,"target":34963}],"accessors":[)"
        R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],)"
        R"("max":[1,1,0]},)"
        R"({"bufferView":1,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,1],)"
        R"("max":[0,0,1]},)"
        R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC2","min":[0,0],"max":[1,1]},)"
        R"({"bufferView":3,"componentType":5123,"count":3,"type":"SCALAR","min":[0],"max":[2]}]})";
    // The JSON chunk is padded with spaces to a multiple of 4.
    REQUIRE(parts.json.size() == (expected_json.size() + 3) / 4 * 4);
    CHECK(parts.json.substr(0, expected_json.size()) == expected_json);
    CHECK(parts.json.substr(expected_json.size()) ==
          std::string(parts.json.size() - expected_json.size(), ' '));
    // The buffer: positions, normals, uvs with v flipped (glTF's origin is the top-left), then
    // 16-bit indices and two zero bytes of padding.
    REQUIRE(parts.bin.size() == 104);
    const float expected[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, // POSITION
                              0, 0, 1, 0, 0, 1, 0, 0, 1, // NORMAL
                              0, 1, 1, 1, 0, 0};         // TEXCOORD_0: (u, 1 - v)
    for (std::size_t k = 0; k < std::size(expected); ++k) {
        INFO("float " << k);
        CHECK(f32_at(parts.bin, 4 * k) == expected[k]);
    }
    CHECK(parts.bin.substr(96) == std::string("\0\0\1\0\2\0\0\0", 8));
}

TEST_CASE(".gltf holds the GLB's JSON with the same buffer as a base64 data URI") {
    for (const geo::MeshData& mesh :
         {triangle(), geo::sphere(1, 7, 5, geo::Tangents::Yes), geo::box(2, 2)}) {
        const Glb glb = split(geo::format_glb(mesh));
        const std::string gltf = geo::format_gltf(mesh);
        const std::string uri = R"(,"uri":"data:application/octet-stream;base64,)";
        const std::size_t at = gltf.find(uri);
        REQUIRE(at != std::string::npos);
        const std::size_t start = at + uri.size();
        const std::size_t end = gltf.find('"', start);
        REQUIRE(end != std::string::npos);
        CHECK(unbase64(std::string_view(gltf).substr(start, end - start)) == glb.bin);
        // Apart from the URI the two JSON texts are the same (the GLB's has trailing spaces).
        const std::string without_uri = gltf.substr(0, at) + gltf.substr(end + 1);
        CHECK(without_uri == glb.json.substr(0, glb.json.find_last_not_of(' ') + 1) + "\n");
        // base64 length: 4 characters per 3 bytes, padded with '='.
        CHECK(end - start == (glb.bin.size() + 2) / 3 * 4);
    }
}

TEST_CASE("glTF: tangents are a VEC4 accessor and a 16-byte-stride view") {
    const geo::MeshData mesh = geo::sphere(1, 4, 3, geo::Tangents::Yes);
    const Glb glb = split(geo::format_glb(mesh));
    const std::size_t n = mesh.vertex_count();
    CHECK(glb.json.find(R"("TEXCOORD_0":2,"TANGENT":3},"indices":4)") != std::string::npos);
    const std::string view = R"({"buffer":0,"byteOffset":)" + std::to_string(32 * n) +
                             R"(,"byteLength":)" + std::to_string(16 * n) +
                             R"(,"byteStride":16,"target":34962})";
    CHECK(glb.json.find(view) != std::string::npos);
    CHECK(glb.json.find(R"("type":"VEC4","min":[)") != std::string::npos);
    for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 4; ++c) {
            CHECK(f32_at(glb.bin, 32 * n + 16 * i + 4 * static_cast<std::size_t>(c)) ==
                  mesh.tangents[i][c]);
        }
    }
}

TEST_CASE("glTF: 16-bit indices up to 65535 vertices, 32-bit beyond") {
    const geo::MeshData small = geo::plane(2, 254); // 255^2 = 65025 vertices
    const geo::MeshData large = geo::plane(2, 255); // 256^2 = 65536 vertices
    REQUIRE(small.vertex_count() == 65025);
    REQUIRE(large.vertex_count() == 65536);
    const Glb a = split(geo::format_glb(small));
    const Glb b = split(geo::format_glb(large));
    CHECK(a.json.find(R"("componentType":5123,"count":)" + std::to_string(small.indices.size()) +
                      R"(,"type":"SCALAR","min":[0],"max":[65024]})") != std::string::npos);
    CHECK(b.json.find(R"("componentType":5125,"count":)" + std::to_string(large.indices.size()) +
                      R"(,"type":"SCALAR","min":[0],"max":[65535]})") != std::string::npos);
    CHECK(a.bin.size() == (32 * small.vertex_count() + 2 * small.indices.size() + 3) / 4 * 4);
    CHECK(b.bin.size() == 32 * large.vertex_count() + 4 * large.indices.size());
    const std::size_t first = 32 * large.vertex_count();
    for (std::size_t k = 0; k < 6; ++k) {
        CHECK(u32_at(b.bin, first + 4 * k) == large.indices[k]);
    }
}

TEST_CASE("glTF: min and max are exact, written so a double reader gets the float back") {
    geo::MeshData m = triangle();
    m.positions[1] = {0.1f, -1e-30f, 3.4e38f};
    const Glb glb = split(geo::format_glb(m));
    // 0.1f is 0.100000001490116119384765625: its shortest double form, not "0.1".
    CHECK(glb.json.find(R"("min":[0,-1.0000000031710769e-30,0],"max":[0.10000000149011612,1,)"
                        R"(3.3999999521443642e+38]})") != std::string::npos);
}

TEST_CASE("glTF: names are JSON-escaped, UTF-8 kept") {
    const std::string glb =
        geo::format_glb(triangle(), {.name = "a\"b\\c\nd\x01 \xc3\xa9", .generator = "g"});
    CHECK(split(glb).json.find(R"("nodes":[{"name":"a\"b\\c\u000ad\u0001 )"
                               "\xc3\xa9"
                               R"(","mesh":0}])") != std::string::npos);
}

TEST_CASE("glTF: unwritable meshes are refused - write_model leaves nothing behind") {
    const fs::path dir = scratch("refused");
    geo::MeshData no_triangles = triangle();
    no_triangles.indices.clear();
    geo::MeshData not_finite = triangle();
    not_finite.normals[2].y = std::numeric_limits<float>::quiet_NaN();
    geo::MeshData broken = triangle();
    broken.indices[2] = 7;
    CHECK_THROWS_WITH_AS(
        (void)geo::format_glb(no_triangles),
        "geometry::format_glb(): a mesh without triangles cannot be written as glTF",
        orrery::PreconditionError);
    CHECK_THROWS_WITH_AS((void)geo::format_gltf(not_finite),
                         "geometry::format_gltf(): vertex 2 has a value that is not finite",
                         orrery::PreconditionError);
    CHECK_THROWS_AS((void)geo::format_glb(geo::MeshData{}), orrery::PreconditionError);
    std::ofstream(dir / "keep.glb") << "old";
    const auto a = geo::write_model(no_triangles, dir / "keep.glb");
    REQUIRE_FALSE(a.ok());
    CHECK(a.error().describe() == (dir / "keep.glb").string() +
                                      ": refusing to write glTF: a mesh without triangles cannot "
                                      "be written as glTF");
    const auto b = geo::write_model(not_finite, dir / "x.gltf");
    REQUIRE_FALSE(b.ok());
    CHECK(b.error().message == "refusing to write glTF: vertex 2 has a value that is not finite");
    const auto c = geo::write_model(broken, dir / "x.glb");
    REQUIRE_FALSE(c.ok());
    CHECK(c.error().message.find("refusing to write an invalid mesh: ") == 0);
    CHECK_FALSE(geo::write_model(triangle(), dir / "no" / "such" / "x.glb").ok());
    CHECK(slurp(dir / "keep.glb") == "old");
    CHECK(std::distance(fs::directory_iterator(dir), {}) == 1);
}

TEST_CASE("glTF: write_model names the node after the file - read_model refuses glTF clearly") {
    const fs::path dir = scratch("write");
    REQUIRE(geo::write_model(triangle(), dir / "My Tri.GLB").ok());
    const std::string bytes = slurp(dir / "My Tri.GLB");
    CHECK(bytes ==
          geo::format_glb(triangle(), {.name = "My Tri",
                                       .generator = "Orrery " + std::string(ORRERY_VERSION)}));
    REQUIRE(geo::write_model(triangle(), dir / "t.gltf").ok());
    CHECK(slurp(dir / "t.gltf").find(R"("generator":"Orrery )") != std::string::npos);
    const auto read = geo::read_model(dir / "t.gltf");
    REQUIRE_FALSE(read.ok());
    CHECK(read.error().message ==
          "cannot read glTF here: geometry::read_model reads .3d and .obj models");
}
