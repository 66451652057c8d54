// The glTF the geometry library writes, read back by an independent reader (Debian's tinygltf,
// linked into this test only): the document's structure, every accessor's count, type, min and max,
// the buffer views' alignment, and every attribute and index value.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include <orrery/geometry/bezier.hpp>
#include <orrery/geometry/model_file.hpp>
#include <orrery/geometry/primitives.hpp>

namespace geo = orrery::geometry;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
    const fs::path dir = fs::path(ORRERY_TEST_OUTPUT_DIR) / "gltf_reader";
    fs::create_directories(dir);
    return dir;
}

// The components of accessor `index` as floats (or integers widened to double), checking the
// view it reads on the way.
std::vector<double> values(const tinygltf::Model& model, int index, int expected_type,
                           int expected_components) {
    REQUIRE(index >= 0);
    REQUIRE(static_cast<std::size_t>(index) < model.accessors.size());
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    CHECK(a.type == expected_type);
    CHECK(a.byteOffset == 0);
    CHECK_FALSE(a.normalized);
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
    CHECK(view.byteOffset % 4 == 0);
    const auto size = static_cast<std::size_t>(
        tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType)));
    const std::size_t element = size * static_cast<std::size_t>(expected_components);
    const std::size_t stride = view.byteStride == 0 ? element : view.byteStride;
    CHECK(stride == element); // tightly packed, one attribute per view
    REQUIRE(view.byteOffset + a.count * stride <= buffer.data.size());
    CHECK(view.byteLength == a.count * stride);
    std::vector<double> out;
    out.reserve(a.count * static_cast<std::size_t>(expected_components));
    for (std::size_t i = 0; i < a.count * static_cast<std::size_t>(expected_components); ++i) {
        const unsigned char* p = buffer.data.data() + view.byteOffset + i * size;
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
            float f = 0;
            std::memcpy(&f, p, 4);
            out.push_back(f);
        } else if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            out.push_back(p[0] | p[1] << 8);
        } else {
            REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
            out.push_back(static_cast<double>(std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 |
                                              std::uint32_t{p[2]} << 16 |
                                              std::uint32_t{p[3]} << 24));
        }
    }
    // min and max: present, and exactly the data's.
    REQUIRE(a.minValues.size() == static_cast<std::size_t>(expected_components));
    REQUIRE(a.maxValues.size() == static_cast<std::size_t>(expected_components));
    for (int c = 0; c < expected_components; ++c) {
        double lo = INFINITY;
        double hi = -INFINITY;
        for (std::size_t i = static_cast<std::size_t>(c); i < out.size();
             i += static_cast<std::size_t>(expected_components)) {
            lo = std::min(lo, out[i]);
            hi = std::max(hi, out[i]);
        }
        CHECK(a.minValues[static_cast<std::size_t>(c)] == lo);
        CHECK(a.maxValues[static_cast<std::size_t>(c)] == hi);
    }
    return out;
}

void check_model(const tinygltf::Model& model, const geo::MeshData& mesh) {
    CHECK(model.asset.version == "2.0");
    CHECK(model.asset.generator.rfind("Orrery ", 0) == 0);
    REQUIRE(model.scenes.size() == 1);
    CHECK(model.defaultScene == 0);
    REQUIRE(model.scenes[0].nodes == std::vector<int>{0});
    REQUIRE(model.nodes.size() == 1);
    CHECK(model.nodes[0].mesh == 0);
    CHECK(model.nodes[0].matrix.empty());
    REQUIRE(model.meshes.size() == 1);
    REQUIRE(model.meshes[0].primitives.size() == 1);
    REQUIRE(model.materials.size() == 1);
    CHECK(model.materials[0].pbrMetallicRoughness.metallicFactor == 0.0);
    CHECK(model.buffers.size() == 1);
    const tinygltf::Primitive& p = model.meshes[0].primitives[0];
    CHECK(p.mode == TINYGLTF_MODE_TRIANGLES);
    CHECK(p.material == 0);
    CHECK(p.attributes.size() == (mesh.has_tangents() ? 4u : 3u));
    const std::size_t n = mesh.vertex_count();
    const auto positions = values(model, p.attributes.at("POSITION"), TINYGLTF_TYPE_VEC3, 3);
    const auto normals = values(model, p.attributes.at("NORMAL"), TINYGLTF_TYPE_VEC3, 3);
    const auto uvs = values(model, p.attributes.at("TEXCOORD_0"), TINYGLTF_TYPE_VEC2, 2);
    // Built as flat lists and compared whole (one assertion each, not one per value).
    std::vector<double> want_positions;
    std::vector<double> want_normals;
    std::vector<double> want_uvs;
    std::vector<double> want_tangents;
    for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) {
            want_positions.push_back(mesh.positions[i][c]);
            want_normals.push_back(mesh.normals[i][c]);
        }
        want_uvs.push_back(mesh.uvs[i].x);
        want_uvs.push_back(1.0f - mesh.uvs[i].y); // glTF's uv origin is the image's top-left
        for (int c = 0; c < 4 && mesh.has_tangents(); ++c) {
            want_tangents.push_back(mesh.tangents[i][c]);
        }
    }
    CHECK(positions == want_positions);
    CHECK(normals == want_normals);
    CHECK(uvs == want_uvs);
    if (mesh.has_tangents()) {
        CHECK(values(model, p.attributes.at("TANGENT"), TINYGLTF_TYPE_VEC4, 4) == want_tangents);
    }
    const auto indices = values(model, p.indices, TINYGLTF_TYPE_SCALAR, 1);
    const auto& a = model.accessors[static_cast<std::size_t>(p.indices)];
    CHECK(a.componentType == (n <= 65535 ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                         : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT));
    CHECK(model.bufferViews[static_cast<std::size_t>(a.bufferView)].target ==
          TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    CHECK(indices == std::vector<double>(mesh.indices.begin(), mesh.indices.end()));
}

} // namespace

TEST_CASE("tinygltf reads the .glb and .gltf write_model writes, value for value") {
    const std::vector<geo::MeshData> meshes = {
        geo::sphere(1, 32, 16),
        geo::sphere(1, 8, 5, geo::Tangents::Yes),
        geo::box(2, 3, geo::Tangents::Yes),
        geo::torus(0.5f, 1.5f, 12, 8),
        geo::plane(2, 256), // 66049 vertices: 32-bit indices
        geo::tessellate(
            geo::read_patches(fs::path(ORRERY_SOURCE_DIR) / "data" / "teapot.patch").value(), 6),
    };
    const fs::path dir = scratch();
    tinygltf::TinyGLTF loader;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        for (const char* ext : {".glb", ".gltf"}) {
            INFO("mesh " << k << ext);
            const fs::path path = dir / ("m" + std::to_string(k) + ext);
            REQUIRE(geo::write_model(meshes[k], path).ok());
            tinygltf::Model model;
            std::string err;
            std::string warn;
            const bool ok = std::string(ext) == ".glb"
                                ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                                : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
            REQUIRE_MESSAGE(ok, err);
            CHECK(err.empty());
            CHECK(warn.empty());
            check_model(model, meshes[k]);
            CHECK(model.nodes[0].name == "m" + std::to_string(k));
        }
    }
}
