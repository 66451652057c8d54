// glTF 2.0 export (docs/formats.md): one mesh, one node, one default material, the attributes in
// one buffer. JSON is written by hand so the geometry library keeps needing GLM only.
#include <orrery/geometry/model_file.hpp>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "detail.hpp"

namespace orrery::geometry {

namespace {

constexpr std::uint32_t float_type = 5126;  // FLOAT
constexpr std::uint32_t ushort_type = 5123; // UNSIGNED_SHORT
constexpr std::uint32_t uint_type = 5125;   // UNSIGNED_INT
constexpr std::uint32_t array_buffer = 34962;
constexpr std::uint32_t element_array_buffer = 34963;
constexpr std::uint64_t glb_limit = std::numeric_limits<std::uint32_t>::max();

// Appends `value` little-endian (glTF buffers are little-endian whatever the host).
template <class T>
void put(std::string& out, T value) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) {
        std::reverse(b, b + sizeof(T));
    }
    out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// A number as JSON. Floats are written as the shortest text of the float *widened to double*, so
// a reader parsing JSON numbers as double gets exactly the float in the buffer (accessor min/max
// must match the data exactly), and one parsing as float gets it too.
void put_number(std::string& out, float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, static_cast<double>(value)).ptr;
    out.append(text, end);
}

void put_number(std::string& out, std::uint64_t value) {
    char text[24];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    out.append(text, end);
}

// A JSON string literal: quotes, backslashes and control characters escaped; other bytes (UTF-8)
// are copied as they are.
void put_string(std::string& out, std::string_view s) {
    out += '"';
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20) {
            static const char hex[] = "0123456789abcdef";
            out += "\\u00";
            out += hex[c >> 4];
            out += hex[c & 15];
        } else {
            out += ch;
        }
    }
    out += '"';
}

std::string base64(std::string_view bytes) {
    static const char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const auto n = std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16 |
                       std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8 |
                       std::uint32_t{static_cast<unsigned char>(bytes[i + 2])};
        out += alphabet[n >> 18];
        out += alphabet[(n >> 12) & 63];
        out += alphabet[(n >> 6) & 63];
        out += alphabet[n & 63];
    }
    if (i < bytes.size()) {
        const bool two = i + 1 < bytes.size();
        const auto n = std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16 |
                       (two ? std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8 : 0u);
        out += alphabet[n >> 18];
        out += alphabet[(n >> 12) & 63];
        out += two ? alphabet[(n >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

struct View {
    std::size_t offset = 0;
    std::size_t length = 0;
    std::uint32_t stride = 0; // 0: none (the index view)
    std::uint32_t target = 0;
};

struct Accessor {
    std::uint32_t component = float_type;
    const char* type = "VEC3";
    int components = 3;
    float min[4] = {0, 0, 0, 0};
    float max[4] = {0, 0, 0, 0};
    std::uint64_t index_min = 0;
    std::uint64_t index_max = 0;
};

// The binary buffer and what describes it.
struct Layout {
    std::string bin;
    std::vector<View> views;
    std::vector<Accessor> accessors; // accessor k reads view k
    bool tangents = false;
};

// Appends `n` vectors of `components` floats (read through `get`) as one view and accessor.
template <class Get>
void add_floats(Layout& layout, std::size_t n, int components, const char* type, Get get) {
    View view;
    view.offset = layout.bin.size();
    view.stride = static_cast<std::uint32_t>(4 * components);
    view.target = array_buffer;
    Accessor a;
    a.type = type;
    a.components = components;
    std::fill(a.min, a.min + 4, std::numeric_limits<float>::infinity());
    std::fill(a.max, a.max + 4, -std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < n; ++i) {
        float v[4];
        get(i, v);
        for (int c = 0; c < components; ++c) {
            put(layout.bin, v[c]);
            a.min[c] = std::min(a.min[c], v[c]);
            a.max[c] = std::max(a.max[c], v[c]);
        }
    }
    view.length = layout.bin.size() - view.offset;
    layout.views.push_back(view);
    layout.accessors.push_back(a);
}

Layout lay_out(const MeshData& mesh) {
    const std::size_t n = mesh.vertex_count();
    Layout layout;
    layout.tangents = mesh.has_tangents();
    const std::size_t index_size = n <= 0xffff ? 2 : 4;
    layout.bin.reserve(n * (layout.tangents ? 48 : 32) + mesh.indices.size() * index_size + 4);
    add_floats(layout, n, 3, "VEC3", [&](std::size_t i, float* v) {
        std::memcpy(v, &mesh.positions[i].x, 3 * sizeof(float));
    });
    add_floats(layout, n, 3, "VEC3", [&](std::size_t i, float* v) {
        std::memcpy(v, &mesh.normals[i].x, 3 * sizeof(float));
    });
    // glTF puts (0,0) at the image's top-left, Orrery at its bottom-left.
    add_floats(layout, n, 2, "VEC2", [&](std::size_t i, float* v) {
        v[0] = mesh.uvs[i].x;
        v[1] = 1.0f - mesh.uvs[i].y;
    });
    if (layout.tangents) {
        // Written as they are: cross(n, t.xyz) * w points along +v, up the image, which is where
        // glTF's normal-map convention (+Y up) wants the bitangent whatever the uv origin.
        add_floats(layout, n, 4, "VEC4", [&](std::size_t i, float* v) {
            std::memcpy(v, &mesh.tangents[i].x, 4 * sizeof(float));
        });
    }
    View view;
    view.offset = layout.bin.size();
    view.target = element_array_buffer;
    Accessor a;
    a.component = index_size == 2 ? ushort_type : uint_type;
    a.type = "SCALAR";
    a.components = 1;
    a.index_min = mesh.indices.empty() ? 0 : std::numeric_limits<std::uint64_t>::max();
    for (const std::uint32_t index : mesh.indices) {
        if (index_size == 2) {
            put(layout.bin, static_cast<std::uint16_t>(index));
        } else {
            put(layout.bin, index);
        }
        a.index_min = std::min<std::uint64_t>(a.index_min, index);
        a.index_max = std::max<std::uint64_t>(a.index_max, index);
    }
    view.length = layout.bin.size() - view.offset;
    layout.views.push_back(view);
    layout.accessors.push_back(a);
    layout.bin.resize((layout.bin.size() + 3) / 4 * 4, '\0'); // the BIN chunk is 4-byte aligned
    return layout;
}

std::string json(const Layout& layout, std::size_t vertices, std::size_t indices,
                 const GltfOptions& options, const std::string* data_uri) {
    std::string j;
    j.reserve(2048 + (data_uri != nullptr ? data_uri->size() : 0));
    j += R"({"asset":{"version":"2.0","generator":)";
    put_string(j, options.generator);
    j += R"(},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":)";
    put_string(j, options.name);
    j += R"(,"mesh":0}],"meshes":[{"name":)";
    put_string(j, options.name);
    j += R"(,"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2)";
    if (layout.tangents) {
        j += R"(,"TANGENT":3)";
    }
    j += R"(},"indices":)";
    put_number(j, std::uint64_t{layout.tangents ? 4u : 3u});
    // The default material: the course's default diffuse grey (200/255), not metallic.
    j += R"(,"material":0,"mode":4}]}],"materials":[{"name":"default","pbrMetallicRoughness":)"
         R"({"baseColorFactor":[0.784313738,0.784313738,0.784313738,1],"metallicFactor":0,)"
         R"("roughnessFactor":0.5}}],"buffers":[{"byteLength":)";
    put_number(j, std::uint64_t{layout.bin.size()});
    if (data_uri != nullptr) {
        j += R"(,"uri":"data:application/octet-stream;base64,)";
        j += *data_uri;
        j += '"';
    }
    j += R"(}],"bufferViews":[)";
    for (std::size_t k = 0; k < layout.views.size(); ++k) {
        const View& v = layout.views[k];
        j += k == 0 ? "{" : ",{";
        j += R"("buffer":0,"byteOffset":)";
        put_number(j, std::uint64_t{v.offset});
        j += R"(,"byteLength":)";
        put_number(j, std::uint64_t{v.length});
        if (v.stride != 0) {
            j += R"(,"byteStride":)";
            put_number(j, std::uint64_t{v.stride});
        }
        j += R"(,"target":)";
        put_number(j, std::uint64_t{v.target});
        j += '}';
    }
    j += R"(],"accessors":[)";
    for (std::size_t k = 0; k < layout.accessors.size(); ++k) {
        const Accessor& a = layout.accessors[k];
        const bool is_index = k + 1 == layout.accessors.size();
        j += k == 0 ? "{" : ",{";
        j += R"("bufferView":)";
        put_number(j, std::uint64_t{k});
        j += R"(,"componentType":)";
        put_number(j, std::uint64_t{a.component});
        j += R"(,"count":)";
        put_number(j, std::uint64_t{is_index ? indices : vertices});
        j += R"(,"type":")";
        j += a.type;
        j += '"';
        for (int bound = 0; bound < 2; ++bound) {
            j += bound == 0 ? R"(,"min":[)" : R"(],"max":[)";
            if (is_index) {
                put_number(j, bound == 0 ? a.index_min : a.index_max);
                continue;
            }
            for (int c = 0; c < a.components; ++c) {
                if (c > 0) {
                    j += ',';
                }
                put_number(j, bound == 0 ? a.min[c] : a.max[c]);
            }
        }
        j += "]}";
    }
    j += "]}";
    return j;
}

} // namespace

std::optional<std::string> detail::gltf_problem(const MeshData& mesh) {
    if (Status s = validate(mesh); !s) {
        return s.error().message;
    }
    if (mesh.triangle_count() == 0) {
        return std::string("a mesh without triangles cannot be written as glTF");
    }
    const auto finite = [](const float* v, int n) {
        for (int c = 0; c < n; ++c) {
            if (!std::isfinite(v[c])) {
                return false;
            }
        }
        return true;
    };
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        if (!finite(&mesh.positions[i].x, 3) || !finite(&mesh.normals[i].x, 3) ||
            !finite(&mesh.uvs[i].x, 2) ||
            (mesh.has_tangents() && !finite(&mesh.tangents[i].x, 4))) {
            return "vertex " + std::to_string(i) + " has a value that is not finite";
        }
    }
    // The GLB header counts bytes in 32 bits (and a .gltf's base64 is 4/3 of that).
    const std::uint64_t bytes =
        std::uint64_t{mesh.vertex_count()} * (mesh.has_tangents() ? 48 : 32) +
        std::uint64_t{mesh.indices.size()} * 4 + 4096;
    if (bytes > glb_limit) {
        return "mesh too large for glTF: about " + std::to_string(bytes) +
               " bytes, a GLB holds at most 4294967295";
    }
    return std::nullopt;
}

std::string format_glb(const MeshData& mesh, const GltfOptions& options) {
    if (auto problem = detail::gltf_problem(mesh)) {
        detail::fail("format_glb", *problem);
    }
    const Layout layout = lay_out(mesh);
    std::string j = json(layout, mesh.vertex_count(), mesh.indices.size(), options, nullptr);
    j.resize((j.size() + 3) / 4 * 4, ' '); // the JSON chunk is padded with spaces
    std::string out;
    const std::size_t total = 12 + 8 + j.size() + 8 + layout.bin.size();
    out.reserve(total);
    put(out, std::uint32_t{0x46546C67}); // "glTF"
    put(out, std::uint32_t{2});
    put(out, static_cast<std::uint32_t>(total));
    put(out, static_cast<std::uint32_t>(j.size()));
    put(out, std::uint32_t{0x4E4F534A}); // "JSON"
    out += j;
    put(out, static_cast<std::uint32_t>(layout.bin.size()));
    put(out, std::uint32_t{0x004E4942}); // "BIN\0"
    out += layout.bin;
    return out;
}

std::string format_gltf(const MeshData& mesh, const GltfOptions& options) {
    if (auto problem = detail::gltf_problem(mesh)) {
        detail::fail("format_gltf", *problem);
    }
    const Layout layout = lay_out(mesh);
    const std::string data = base64(layout.bin);
    std::string j = json(layout, mesh.vertex_count(), mesh.indices.size(), options, &data);
    j += '\n';
    return j;
}

} // namespace orrery::geometry
