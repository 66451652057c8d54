#pragma once
// Hand-written glTF 2.0 files in the shape exporters write them (Blender's glTF I/O, the
// glTF-Sample-Models): one bufferView per accessor with its target, min/max on POSITION, the
// buffer as a base64 data URI (.gltf) or the BIN chunk (.glb), materials with
// pbrMetallicRoughness. The model is a square in the XZ plane facing +Y, x and z in [-1, 1]:
//   POSITION (-1,0,1) (1,0,1) (1,0,-1) (-1,0,-1), NORMAL +Y, TEXCOORD_0 (0,1) (1,1) (1,0) (0,0)
//   (glTF's uv origin is the image's top-left), indices 0 1 2  0 2 3 (counter-clockwise from +Y).
// Tests build broken files from these by editing the JSON text, as a hostile or buggy tool would.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace orrery::testing {

inline std::string base64(std::string_view bytes) {
    static constexpr char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const auto n = (std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16) |
                       (std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
        for (int s = 18; s >= 0; s -= 6) {
            out += alphabet[(n >> s) & 63U];
        }
    }
    if (i < bytes.size()) {
        std::uint32_t n = std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16;
        if (i + 1 < bytes.size()) {
            n |= std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8;
        }
        out += alphabet[(n >> 18) & 63U];
        out += alphabet[(n >> 12) & 63U];
        out += i + 1 < bytes.size() ? alphabet[(n >> 6) & 63U] : '=';
        out += '=';
    }
    return out;
}

template <class T>
void append_le(std::string& out, T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T)); // the test machines are little-endian, as glTF is
    out.append(b, sizeof(T));
}

/// The parts of the square's glTF that tests vary.
struct GltfSquare {
    /// 5121 (unsigned byte), 5123 (unsigned short) or 5125 (unsigned int); 0: no indices (the
    /// six corners as their own vertices, non-indexed).
    int index_type = 5123;
    std::string nodes = R"([{"mesh":0,"name":"Plane"}])";
    std::string scene_nodes = "[0]";
    std::string materials = R"([{"doubleSided":false,"name":"Material","pbrMetallicRoughness":)"
                            R"({"baseColorFactor":[0.8,0.4,0.2,1],"metallicFactor":0,)"
                            R"("roughnessFactor":0.5}}])";
    std::string mode; ///< e.g. `,"mode":1`; empty: TRIANGLES by default
    /// Extra top-level members, each starting with a comma (`,"images":[...]`).
    std::string extra;
    /// The buffer's uri: empty for a data URI (a .gltf) or none (a .glb), else this name.
    std::string buffer_uri;
};

/// The square's binary buffer: positions, normals, uvs, then the indices (each 4-aligned).
inline std::string gltf_square_bin(int index_type) {
    std::string bin;
    const float p[4][3] = {{-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}};
    const float t[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    const int order[6] = {0, 1, 2, 0, 2, 3};
    const int vertices = index_type == 0 ? 6 : 4;
    const auto corner = [&](int v) { return index_type == 0 ? order[v] : v; };
    for (int v = 0; v < vertices; ++v) {
        for (float c : p[corner(v)]) {
            append_le(bin, c);
        }
    }
    for (int v = 0; v < vertices; ++v) {
        for (float c : {0.0f, 1.0f, 0.0f}) {
            append_le(bin, c);
        }
    }
    for (int v = 0; v < vertices; ++v) {
        for (float c : t[corner(v)]) {
            append_le(bin, c);
        }
    }
    for (int i : order) {
        if (index_type == 5121) {
            append_le(bin, static_cast<std::uint8_t>(i));
        } else if (index_type == 5123) {
            append_le(bin, static_cast<std::uint16_t>(i));
        } else if (index_type == 5125) {
            append_le(bin, static_cast<std::uint32_t>(i));
        }
    }
    while (bin.size() % 4 != 0) {
        bin += '\0';
    }
    return bin;
}

/// The square's JSON; `for_glb`: the buffer without uri (the BIN chunk).
inline std::string gltf_square_json(const GltfSquare& g, std::string_view bin, bool for_glb) {
    const int vertices = g.index_type == 0 ? 6 : 4;
    const int f3 = vertices * 12;
    const int f2 = vertices * 8;
    const int index_size = g.index_type == 5121 ? 1 : g.index_type == 5123 ? 2 : 4;
    const std::string n = std::to_string(vertices);
    std::string j = R"({"asset":{"generator":"Khronos glTF Blender I/O v3.4.50","version":"2.0"},)";
    j += R"("scene":0,"scenes":[{"name":"Scene","nodes":)" + g.scene_nodes + "}],";
    j += R"("nodes":)" + g.nodes + ",";
    j += R"("materials":)" + g.materials + ",";
    j += R"("meshes":[{"name":"Plane","primitives":[{"attributes":{"POSITION":0,"NORMAL":1,)"
         R"("TEXCOORD_0":2})";
    j += g.index_type != 0 ? R"(,"indices":3)" : "";
    j += R"(,"material":0)" + g.mode + "}]}],";
    j += R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" + n +
         R"(,"max":[1,0,1],"min":[-1,0,-1],"type":"VEC3"},)";
    j += R"({"bufferView":1,"componentType":5126,"count":)" + n + R"(,"type":"VEC3"},)";
    j += R"({"bufferView":2,"componentType":5126,"count":)" + n + R"(,"type":"VEC2"})";
    if (g.index_type != 0) {
        j += R"(,{"bufferView":3,"componentType":)" + std::to_string(g.index_type) +
             R"(,"count":6,"type":"SCALAR"})";
    }
    j += "],";
    j += R"("bufferViews":[{"buffer":0,"byteLength":)" + std::to_string(f3) +
         R"(,"byteOffset":0,"target":34962},)";
    j += R"({"buffer":0,"byteLength":)" + std::to_string(f3) + R"(,"byteOffset":)" +
         std::to_string(f3) + R"(,"target":34962},)";
    j += R"({"buffer":0,"byteLength":)" + std::to_string(f2) + R"(,"byteOffset":)" +
         std::to_string(2 * f3) + R"(,"target":34962})";
    if (g.index_type != 0) {
        j += R"(,{"buffer":0,"byteLength":)" + std::to_string(6 * index_size) +
             R"(,"byteOffset":)" + std::to_string(2 * f3 + f2) + R"(,"target":34963})";
    }
    j += "],";
    j += R"("buffers":[{"byteLength":)" + std::to_string(bin.size());
    if (!g.buffer_uri.empty()) {
        j += R"(,"uri":")" + g.buffer_uri + "\"";
    } else if (!for_glb) {
        j += R"(,"uri":"data:application/octet-stream;base64,)" + base64(bin) + "\"";
    }
    j += "}]" + g.extra + "}";
    return j;
}

/// A GLB container around `json` and `bin` (each chunk padded to 4 bytes: JSON with spaces).
inline std::string glb_container(std::string json, std::string bin) {
    while (json.size() % 4 != 0) {
        json += ' ';
    }
    while (bin.size() % 4 != 0) {
        bin += '\0';
    }
    std::string out = "glTF";
    append_le(out, std::uint32_t{2});
    append_le(
        out, static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
    append_le(out, static_cast<std::uint32_t>(json.size()));
    out += "JSON";
    out += json;
    if (!bin.empty()) {
        append_le(out, static_cast<std::uint32_t>(bin.size()));
        out += std::string("BIN\0", 4);
        out += bin;
    }
    return out;
}

/// The square as a .gltf text with its buffer as a data URI.
inline std::string gltf_square(const GltfSquare& g = {}) {
    return gltf_square_json(g, gltf_square_bin(g.index_type), false);
}

/// The square as .glb bytes; `image` (encoded bytes), when given, is appended to the BIN chunk
/// as a buffer view that images[0] names (the JSON's `extra` must then hold the images and
/// textures that use bufferView 4, or 3 without indices).
inline std::string glb_square(const GltfSquare& g = {}, std::string_view image = {}) {
    std::string bin = gltf_square_bin(g.index_type);
    std::string json = gltf_square_json(
        g, bin + std::string(image) + std::string((4 - image.size() % 4) % 4, '\0'), true);
    if (!image.empty()) {
        const std::string view = R"(,{"buffer":0,"byteLength":)" + std::to_string(image.size()) +
                                 R"(,"byteOffset":)" + std::to_string(bin.size()) + "}";
        json.insert(json.find("],\"buffers\""), view);
        bin += image;
    }
    return glb_container(std::move(json), std::move(bin));
}

} // namespace orrery::testing
