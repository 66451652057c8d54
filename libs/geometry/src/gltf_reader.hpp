#pragma once
// The glTF reader's private parts (model_gltf_read.cpp: files, accessors, nodes, primitives;
// model_gltf_material.cpp: materials and images), in one class over a parsed tinygltf::Model.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <tiny_gltf.h>

#include <orrery/geometry/model.hpp>

namespace orrery::geometry::gltf {

// Thrown inside the reader only, caught in read_gltf: the message names the JSON element.
struct Bad {
    std::string message;
};

inline std::string element(const char* kind, std::size_t index) {
    return std::string(kind) + "[" + std::to_string(index) + "]";
}

inline std::size_t component_size(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

// One accessor, checked: where its elements are and how to read them.

struct View {
    const unsigned char* data = nullptr;
    std::size_t count = 0;
    std::size_t stride = 0;
    int component_type = 0;
    int components = 0;
    bool normalized = false;

    // Component c of element i as a float (normalised integers mapped as the specification says).
    [[nodiscard]] float get(std::size_t i, int c) const {
        const unsigned char* p =
            data + i * stride + static_cast<std::size_t>(c) * component_size(component_type);
        switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<float>(static_cast<std::int8_t>(*p));
            return normalized ? std::max(v / 127.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const auto v = static_cast<float>(*p);
            return normalized ? v / 255.0f : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t s;
            std::memcpy(&s, p, 2);
            return normalized ? std::max(static_cast<float>(s) / 32767.0f, -1.0f)
                              : static_cast<float>(s);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t u;
            std::memcpy(&u, p, 2);
            return normalized ? static_cast<float>(u) / 65535.0f : static_cast<float>(u);
        }
        default: {
            std::uint32_t u;
            std::memcpy(&u, p, 4);
            return static_cast<float>(u);
        }
        }
    }
    // Element i as a vector of N floats (a float accessor is copied, the common case).
    template <int N>
    [[nodiscard]] glm::vec<N, float> vec(std::size_t i) const {
        glm::vec<N, float> v;
        if (component_type == TINYGLTF_COMPONENT_TYPE_FLOAT) {
            std::memcpy(&v, data + i * stride, sizeof(v));
            return v;
        }
        for (int c = 0; c < N; ++c) {
            v[c] = get(i, c);
        }
        return v;
    }
    [[nodiscard]] std::uint32_t index(std::size_t i) const {
        const unsigned char* p = data + i * stride;
        switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t u;
            std::memcpy(&u, p, 2);
            return u;
        }
        default: {
            std::uint32_t u;
            std::memcpy(&u, p, 4);
            return u;
        }
        }
    }
};

class Reader {
public:
    Reader(const tinygltf::Model& model, std::filesystem::path path)
        : m_(model), path_(std::move(path)), folder_(path_.parent_path()) {}

    ModelData read();
    /// The material material(index) makes, alone (the direct GLB reader's one material).
    Material material_only(int index) { return materials_[material(index)]; }

private:
    struct Bucket {
        MeshData mesh;
        std::uint32_t material = 0;
    };

    View accessor(int index, const std::string& user, std::initializer_list<int> types,
                  std::initializer_list<int> component_types) const;
    void node(int index, const glm::mat4& parent, int depth);
    void primitive(const tinygltf::Primitive& p, const std::string& where, const glm::mat4& world);
    std::uint32_t material(int index);
    TextureRef texture(const tinygltf::TextureInfo& info, const std::string& where);
    void warn(std::string message) {
        warnings_.push_back(Error{path_.string(), 0, std::move(message)});
    }

    const tinygltf::Model& m_;
    std::filesystem::path path_;
    std::filesystem::path folder_;
    std::vector<Material> materials_;
    std::map<int, std::uint32_t> material_of_; // glTF material index (-1: none) -> materials_
    std::vector<Bucket> buckets_;              // one per materials_ entry, same order
    std::map<int, glm::vec4> uv_transform_;    // per materials_ entry: scale xy, offset zw
    std::vector<char> visiting_;
    std::vector<Error> warnings_;
    std::size_t skipped_primitives_ = 0;
};

/// The direct GLB reader (model_glb_direct.cpp): reads `path` into `out` (reusing its arrays'
/// capacity) and returns true when the file is in its subset (docs/formats.md, "Fast .glb
/// loading"); returns false, declining, for anything else, valid or not (`out` is then
/// unspecified): read_gltf() then reads the file with tinygltf.
bool read_glb_direct(const std::filesystem::path& path, ModelData& out);

} // namespace orrery::geometry::gltf
