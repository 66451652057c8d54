// The direct GLB reader (docs/formats.md, "Fast .glb loading"): the common mesh-only .glb (one
// buffer in the BIN chunk, one triangle primitive of float attributes, nodes without transforms,
// a material of factors only, no images) read without tinygltf. Profiled on the 1e6-vertex
// benchmark file, tinygltf's path spent its time in fresh memory, not in parsing: the whole file
// read into a new string, tinygltf's copy of the BIN chunk into its buffer, the mesh's new
// vectors zero-filled and then filled again (page faults at ~10 us per 4 KiB page, memset and
// memmove were ~75 % of the samples). Here the JSON chunk alone is parsed (a small JSON reader of
// our own: the file's JSON is a few kilobytes) and each accessor's bytes are read with pread()
// straight into the caller's arrays, block by block, each block checked (normals) or converted
// (uv flip, index range) while it is in cache.
//
// Anything outside that subset (and any file the checks below do not like) is not an error here:
// the reader declines and read_gltf() reads the file with tinygltf, whose messages name the JSON
// element. So both readers give the same ModelData on every file the direct one takes (tested on
// the fixtures), and the same errors on every other.
#include "gltf_reader.hpp"

#include <fcntl.h>
#include <unistd.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <future>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include <glm/geometric.hpp>

namespace orrery::geometry::gltf {

// The BIN chunk's floats and integers are read as they lie: glTF is little-endian, like the
// machines Orrery runs on.
static_assert(std::endian::native == std::endian::little);

namespace {

namespace fs = std::filesystem;

// ---- A small JSON reader: enough for a glTF's JSON chunk. Any doubt (a \u escape, deep
// nesting, a malformed text) declines the file, which tinygltf then reads or refuses. ----

struct Json {
    enum class Type { Null, Bool, Number, String, Array, Object };
    Type type = Type::Null;
    bool boolean = false;
    double number = 0.0;
    bool integral = false; // written without fraction or exponent
    std::string text;
    std::vector<Json> items; // Array
    // Object, in file order: keys[i] names values[i] (two vectors, not pairs: a std::pair of an
    // incomplete Json is not allowed, which clang's library checks).
    std::vector<std::string> keys;
    std::vector<Json> values;

    [[nodiscard]] const Json* find(std::string_view key) const {
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (keys[i] == key) {
                return &values[i];
            }
        }
        return nullptr;
    }
};

class JsonParser {
public:
    explicit JsonParser(std::string_view s) : s_(s) {}

    std::optional<Json> document() {
        Json out;
        ws();
        if (!value(out, 0)) {
            return std::nullopt;
        }
        ws();
        return i_ == s_.size() ? std::optional<Json>(std::move(out)) : std::nullopt;
    }

private:
    void ws() {
        while (i_ < s_.size() &&
               (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) {
            ++i_;
        }
    }
    bool literal(std::string_view word) {
        if (s_.substr(i_, word.size()) != word) {
            return false;
        }
        i_ += word.size();
        return true;
    }
    bool string(std::string& out) {
        if (i_ >= s_.size() || s_[i_] != '"') {
            return false;
        }
        ++i_;
        while (i_ < s_.size()) {
            const char c = s_[i_++];
            if (c == '"') {
                return true;
            }
            if (static_cast<unsigned char>(c) < 0x20) {
                return false;
            }
            if (c != '\\') {
                out += c;
                continue;
            }
            if (i_ >= s_.size()) {
                return false;
            }
            switch (s_[i_++]) {
            case '"':
                out += '"';
                break;
            case '\\':
                out += '\\';
                break;
            case '/':
                out += '/';
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'n':
                out += '\n';
                break;
            case 'r':
                out += '\r';
                break;
            case 't':
                out += '\t';
                break;
            default:
                return false; // \u: left to tinygltf
            }
        }
        return false;
    }
    bool number(Json& out) {
        const std::size_t start = i_;
        if (i_ < s_.size() && s_[i_] == '-') {
            ++i_;
        }
        bool integral = true;
        while (i_ < s_.size()) {
            const char c = s_[i_];
            if (c >= '0' && c <= '9') {
                ++i_;
            } else if (c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-') {
                integral = false;
                ++i_;
            } else {
                break;
            }
        }
        const char* first = s_.data() + start;
        const char* last = s_.data() + i_;
        const auto [end, ec] = std::from_chars(first, last, out.number);
        if (ec != std::errc() || end != last || !std::isfinite(out.number)) {
            return false;
        }
        out.type = Json::Type::Number;
        out.integral = integral;
        return true;
    }
    bool value(Json& out, int depth) {
        if (depth > 32 || i_ >= s_.size()) {
            return false;
        }
        const char c = s_[i_];
        if (c == '{') {
            ++i_;
            out.type = Json::Type::Object;
            ws();
            if (i_ < s_.size() && s_[i_] == '}') {
                ++i_;
                return true;
            }
            while (true) {
                ws();
                std::string key;
                if (!string(key)) {
                    return false;
                }
                ws();
                if (i_ >= s_.size() || s_[i_++] != ':') {
                    return false;
                }
                ws();
                Json v;
                if (!value(v, depth + 1) || out.find(key) != nullptr) {
                    return false; // a duplicate key: which one wins is tinygltf's business
                }
                out.keys.push_back(std::move(key));
                out.values.push_back(std::move(v));
                ws();
                if (i_ < s_.size() && s_[i_] == ',') {
                    ++i_;
                    continue;
                }
                return i_ < s_.size() && s_[i_++] == '}';
            }
        }
        if (c == '[') {
            ++i_;
            out.type = Json::Type::Array;
            ws();
            if (i_ < s_.size() && s_[i_] == ']') {
                ++i_;
                return true;
            }
            while (true) {
                ws();
                Json v;
                if (!value(v, depth + 1)) {
                    return false;
                }
                out.items.push_back(std::move(v));
                ws();
                if (i_ < s_.size() && s_[i_] == ',') {
                    ++i_;
                    continue;
                }
                return i_ < s_.size() && s_[i_++] == ']';
            }
        }
        if (c == '"') {
            out.type = Json::Type::String;
            return string(out.text);
        }
        if (c == 't' || c == 'f') {
            out.type = Json::Type::Bool;
            out.boolean = c == 't';
            return literal(c == 't' ? "true" : "false");
        }
        if (c == 'n') {
            return literal("null");
        }
        return number(out);
    }

    std::string_view s_;
    std::size_t i_ = 0;
};

// Declines the file: thrown inside, caught by read_glb_direct().
struct Decline {};

void require(bool ok) {
    if (!ok) {
        throw Decline{};
    }
}

// Only these keys in this object (anything else may need tinygltf's reading).
void only(const Json& object, std::initializer_list<std::string_view> keys) {
    require(object.type == Json::Type::Object);
    for (const std::string& k : object.keys) {
        require(std::find(keys.begin(), keys.end(), k) != keys.end());
    }
}

const Json& member(const Json& object, std::string_view key) {
    const Json* v = object.find(key);
    require(v != nullptr);
    return *v;
}

const Json& array(const Json& object, std::string_view key) {
    const Json& v = member(object, key);
    require(v.type == Json::Type::Array);
    return v;
}

// A whole number in [0, limit].
std::uint64_t whole(const Json& v, std::uint64_t limit = std::uint64_t{1} << 53) {
    require(v.type == Json::Type::Number && v.integral && v.number >= 0.0 &&
            v.number <= static_cast<double>(limit));
    return static_cast<std::uint64_t>(v.number);
}

std::uint64_t whole_or(const Json& object, std::string_view key, std::uint64_t fallback) {
    const Json* v = object.find(key);
    return v == nullptr ? fallback : whole(*v);
}

double number_or(const Json& object, std::string_view key, double fallback) {
    const Json* v = object.find(key);
    if (v == nullptr) {
        return fallback;
    }
    require(v->type == Json::Type::Number);
    return v->number;
}

std::vector<double> numbers(const Json& v, std::size_t count) {
    require(v.type == Json::Type::Array && v.items.size() == count);
    std::vector<double> out;
    for (const Json& item : v.items) {
        require(item.type == Json::Type::Number);
        out.push_back(item.number);
    }
    return out;
}

constexpr std::uint32_t chunk_json = 0x4E4F534A;
constexpr std::uint32_t chunk_bin = 0x004E4942;
constexpr int component_float = 5126;
constexpr int component_u8 = 5121;
constexpr int component_u16 = 5123;
constexpr int component_u32 = 5125;

// An open file, read with pread() (no seek state, no stdio buffer in between).
class File {
public:
    explicit File(const fs::path& path) : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}
    ~File() {
        if (fd_ >= 0) {
            ::close(fd_);
        }
    }
    File(const File&) = delete;
    File& operator=(const File&) = delete;
    [[nodiscard]] bool open() const noexcept { return fd_ >= 0; }
    // Reads exactly `size` bytes at `offset`, or declines.
    void read(void* to, std::size_t size, std::uint64_t offset) const {
        auto* bytes = static_cast<char*>(to);
        while (size > 0) {
            const ssize_t n = ::pread(fd_, bytes, size, static_cast<off_t>(offset));
            require(n > 0);
            bytes += n;
            size -= static_cast<std::size_t>(n);
            offset += static_cast<std::uint64_t>(n);
        }
    }

private:
    int fd_;
};

// One accessor of the primitive, checked against its view and the buffer: where its bytes are.
struct Span {
    std::uint64_t offset = 0; // in the file
    std::uint64_t count = 0;
    int component = 0;
};

// Elements read per block: a block of normals (12 B each, 384 KiB) or indices (4 B) stays in
// L2 while it is checked or converted, and the blocks are few enough (~250 preads for the
// benchmark's 56 MB) that the system calls do not count.
constexpr std::size_t block = 32768;

// Reader::primitive's normal rule, n / length(n), a zero or non-finite length giving +Y, on
// floats: (x x + y y) + z z, its square root and three divisions, as glm::length() and glm's
// division compute them. Four normals at a time with SSE2 (GCC does not vectorise the
// three-float stride; sqrtps and divps round as sqrtss and divss do, so the floats are the same).
void normalise(float* f, std::size_t count) {
    std::size_t i = 0;
#if defined(__SSE2__)
    const __m128 zero = _mm_setzero_ps();
    const __m128 one = _mm_set1_ps(1.0f);
    const __m128 largest = _mm_set1_ps(std::numeric_limits<float>::max());
    for (; i + 4 <= count; i += 4) {
        float* p = f + 3 * i;
        const __m128 a = _mm_loadu_ps(p);     // x0 y0 z0 x1
        const __m128 b = _mm_loadu_ps(p + 4); // y1 z1 x2 y2
        const __m128 c = _mm_loadu_ps(p + 8); // z2 x3 y3 z3
        const __m128 x = _mm_shuffle_ps(a, _mm_shuffle_ps(b, c, _MM_SHUFFLE(0, 1, 0, 2)),
                                        _MM_SHUFFLE(2, 0, 3, 0));
        const __m128 y =
            _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 0, 1)),
                           _mm_shuffle_ps(b, c, _MM_SHUFFLE(0, 2, 0, 3)), _MM_SHUFFLE(2, 0, 2, 0));
        const __m128 z = _mm_shuffle_ps(_mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 1, 0, 2)), c,
                                        _MM_SHUFFLE(3, 0, 2, 0));
        const __m128 len = _mm_sqrt_ps(
            _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(z, z)));
        const __m128 ok = _mm_and_ps(_mm_cmpgt_ps(len, zero), _mm_cmple_ps(len, largest));
        const __m128 nx = _mm_and_ps(ok, _mm_div_ps(x, len));
        const __m128 ny = _mm_or_ps(_mm_and_ps(ok, _mm_div_ps(y, len)), _mm_andnot_ps(ok, one));
        const __m128 nz = _mm_and_ps(ok, _mm_div_ps(z, len));
        _mm_storeu_ps(p, _mm_shuffle_ps(_mm_shuffle_ps(nx, ny, _MM_SHUFFLE(0, 0, 0, 0)),
                                        _mm_shuffle_ps(nz, nx, _MM_SHUFFLE(0, 1, 0, 0)),
                                        _MM_SHUFFLE(2, 0, 2, 0)));
        _mm_storeu_ps(p + 4, _mm_shuffle_ps(_mm_shuffle_ps(ny, nz, _MM_SHUFFLE(0, 1, 0, 1)),
                                            _mm_shuffle_ps(nx, ny, _MM_SHUFFLE(0, 2, 0, 2)),
                                            _MM_SHUFFLE(2, 0, 2, 0)));
        _mm_storeu_ps(p + 8, _mm_shuffle_ps(_mm_shuffle_ps(nz, nx, _MM_SHUFFLE(0, 3, 0, 2)),
                                            _mm_shuffle_ps(ny, nz, _MM_SHUFFLE(0, 3, 0, 3)),
                                            _MM_SHUFFLE(2, 0, 2, 0)));
    }
#endif
    for (; i < count; ++i) {
        const float x = f[3 * i];
        const float y = f[3 * i + 1];
        const float z = f[3 * i + 2];
        const float len = std::sqrt(x * x + y * y + z * z);
        const bool ok = len > 0.0f && len <= std::numeric_limits<float>::max();
        f[3 * i] = ok ? x / len : 0.0f;
        f[3 * i + 1] = ok ? y / len : 1.0f;
        f[3 * i + 2] = ok ? z / len : 0.0f;
    }
}

// The index check and the uv flip are auto-vectorised loops: with GCC also for AVX2, chosen at
// run time (an ifunc), which halves the index check where the CPU has it (SSE2 has no unsigned
// compare: three instructions per four indices).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define ORRERY_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ORRERY_VECTOR_CLONES
#endif

// Whether every index is below `limit` (no early exit: the loop vectorises).
ORRERY_VECTOR_CLONES bool below(const std::uint32_t* v, std::size_t count, std::uint32_t limit) {
    std::uint32_t bad = 0;
    for (std::size_t i = 0; i < count; ++i) {
        bad |= static_cast<std::uint32_t>(v[i] >= limit);
    }
    return bad == 0;
}

// Whether every float is finite: exponent bits not all ones (no early exit: the loop vectorises).
ORRERY_VECTOR_CLONES bool finite(const float* f, std::size_t count) {
    std::uint32_t bad = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const auto bits = std::bit_cast<std::uint32_t>(f[i]);
        bad |= static_cast<std::uint32_t>((bits & 0x7F800000u) == 0x7F800000u);
    }
    return bad == 0;
}

ORRERY_VECTOR_CLONES void flip_v(float* f, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
        f[2 * i + 1] = 1.0f - f[2 * i + 1]; // glTF's origin is the image's top-left
    }
}

} // namespace

bool read_glb_direct(const fs::path& path, ModelData& out) {
    try {
        std::error_code ec;
        const std::uint64_t size = fs::file_size(path, ec);
        require(!ec && fs::is_regular_file(path, ec) && size >= 20 && size <= max_gltf_file_bytes);
        const File file(path);
        require(file.open());
        std::uint32_t header[5];
        file.read(header, sizeof(header), 0);
        require(header[0] == 0x46546C67 && header[1] == 2 && header[2] == size &&
                header[4] == chunk_json && header[3] % 4 == 0 &&
                20 + std::uint64_t{header[3]} + 8 <= size);
        const std::uint64_t bin_header = 20 + std::uint64_t{header[3]};
        std::uint32_t bin[2];
        file.read(bin, sizeof(bin), bin_header);
        const std::uint64_t bin_start = bin_header + 8;
        require(bin[1] == chunk_bin && bin_start + bin[0] <= size);
        std::string text(header[3], '\0');
        file.read(text.data(), text.size(), 20);
        std::optional<Json> parsed = JsonParser(text).document();
        require(parsed.has_value());
        const Json& root = *parsed;
        only(root, {"asset", "scene", "scenes", "nodes", "meshes", "materials", "accessors",
                    "bufferViews", "buffers", "extras"});
        const Json& asset = member(root, "asset");
        require(asset.type == Json::Type::Object);
        const Json& version = member(asset, "version");
        require(version.type == Json::Type::String && version.text == "2.0");

        // One buffer: the BIN chunk.
        const Json& buffers = array(root, "buffers");
        require(buffers.items.size() == 1);
        only(buffers.items[0], {"byteLength", "name", "extras"});
        const std::uint64_t buffer_length = whole(member(buffers.items[0], "byteLength"));
        require(buffer_length <= bin[0]);

        // The nodes the scene draws: without transforms or children, at most one with a mesh.
        const Json& nodes = array(root, "nodes");
        std::vector<std::uint64_t> roots;
        if (const Json* scenes = root.find("scenes"); scenes != nullptr) {
            require(scenes->type == Json::Type::Array && !scenes->items.empty());
            const std::uint64_t s = whole_or(root, "scene", 0);
            require(s < scenes->items.size());
            const Json& scene = scenes->items[s];
            only(scene, {"name", "nodes", "extras"});
            for (const Json& n : array(scene, "nodes").items) {
                roots.push_back(whole(n));
            }
        } else {
            require(root.find("scene") == nullptr);
            for (std::uint64_t i = 0; i < nodes.items.size(); ++i) {
                roots.push_back(i);
            }
        }
        std::optional<std::uint64_t> mesh_index;
        for (const std::uint64_t n : roots) {
            require(n < nodes.items.size());
            const Json& node = nodes.items[n];
            only(node, {"name", "mesh", "extras"});
            if (const Json* m = node.find("mesh"); m != nullptr) {
                require(!mesh_index);
                mesh_index = whole(*m);
            }
        }
        require(mesh_index.has_value());
        const Json& meshes = array(root, "meshes");
        require(*mesh_index < meshes.items.size());
        const Json& mesh = meshes.items[*mesh_index];
        only(mesh, {"name", "primitives", "extras"});
        const Json& primitives = array(mesh, "primitives");
        require(primitives.items.size() == 1);
        const Json& primitive = primitives.items[0];
        only(primitive, {"attributes", "indices", "material", "mode", "extras"});
        require(whole_or(primitive, "mode", 4) == 4);
        const Json& attributes = member(primitive, "attributes");
        require(attributes.type == Json::Type::Object);

        const Json& accessors = array(root, "accessors");
        const Json& views = array(root, "bufferViews");
        // An accessor, tightly packed in its view, inside the buffer: else declined.
        const auto span = [&](const Json& index, std::string_view type,
                              std::initializer_list<int> components) {
            const std::uint64_t a = whole(index);
            require(a < accessors.items.size());
            const Json& accessor = accessors.items[a];
            only(accessor, {"bufferView", "byteOffset", "componentType", "count", "type", "min",
                            "max", "name", "extras"});
            const Json& t = member(accessor, "type");
            require(t.type == Json::Type::String && t.text == type);
            const auto component = static_cast<int>(whole(member(accessor, "componentType")));
            require(std::find(components.begin(), components.end(), component) != components.end());
            const std::uint64_t count = whole(member(accessor, "count"), std::uint64_t{1} << 32);
            require(count > 0);
            const std::uint64_t v = whole(member(accessor, "bufferView"));
            require(v < views.items.size());
            const Json& view = views.items[v];
            only(view,
                 {"buffer", "byteOffset", "byteLength", "byteStride", "target", "name", "extras"});
            require(whole(member(view, "buffer")) == 0);
            const std::uint64_t view_offset = whole_or(view, "byteOffset", 0);
            const std::uint64_t view_length = whole(member(view, "byteLength"));
            const std::uint64_t components_per = type == "VEC3" ? 3 : type == "VEC2" ? 2 : 1;
            const std::uint64_t element =
                components_per * static_cast<std::uint64_t>(component_size(component));
            require(whole_or(view, "byteStride", element) == element);
            const std::uint64_t offset = whole_or(accessor, "byteOffset", 0);
            require(offset % static_cast<std::uint64_t>(component_size(component)) == 0);
            require(view_offset <= buffer_length && view_length <= buffer_length - view_offset);
            require(offset <= view_length && count * element <= view_length - offset);
            return Span{bin_start + view_offset + offset, count, component};
        };
        const Span positions = span(member(attributes, "POSITION"), "VEC3", {component_float});
        const Json* normal_index = attributes.find("NORMAL");
        require(normal_index != nullptr); // without: flat normals, tinygltf's path
        const Span normals = span(*normal_index, "VEC3", {component_float});
        std::optional<Span> uvs;
        if (const Json* k = attributes.find("TEXCOORD_0"); k != nullptr) {
            uvs = span(*k, "VEC2", {component_float});
        }
        const std::uint64_t n = positions.count;
        require(normals.count == n && (!uvs || uvs->count == n));
        std::optional<Span> indices;
        if (const Json* k = primitive.find("indices"); k != nullptr) {
            indices = span(*k, "SCALAR", {component_u8, component_u16, component_u32});
        }
        const std::uint64_t corners = indices ? indices->count : n;
        // 32-bit indices and part sizes, as Reader::primitive checks.
        require(corners % 3 == 0 && n <= 0xFFFFFFFFu && corners <= 0xFFFFFFFFu);

        // The material: factors only (a texture, an extension, doubleSided: tinygltf's path).
        tinygltf::Material material;
        material.emissiveFactor = {0.0, 0.0, 0.0};
        int material_index = -1;
        if (const Json* k = primitive.find("material"); k != nullptr) {
            const std::uint64_t m = whole(*k);
            const Json& materials = array(root, "materials");
            require(m < materials.items.size());
            material_index = static_cast<int>(m);
            const Json& g = materials.items[m];
            only(g, {"name", "pbrMetallicRoughness", "emissiveFactor", "alphaMode", "alphaCutoff",
                     "doubleSided", "extras"});
            if (const Json* name = g.find("name"); name != nullptr) {
                require(name->type == Json::Type::String);
                material.name = name->text;
            }
            if (const Json* pbr = g.find("pbrMetallicRoughness"); pbr != nullptr) {
                only(*pbr, {"baseColorFactor", "metallicFactor", "roughnessFactor", "extras"});
                if (const Json* b = pbr->find("baseColorFactor"); b != nullptr) {
                    material.pbrMetallicRoughness.baseColorFactor = numbers(*b, 4);
                }
                material.pbrMetallicRoughness.metallicFactor =
                    number_or(*pbr, "metallicFactor", 1.0);
                material.pbrMetallicRoughness.roughnessFactor =
                    number_or(*pbr, "roughnessFactor", 1.0);
            }
            if (const Json* e = g.find("emissiveFactor"); e != nullptr) {
                material.emissiveFactor = numbers(*e, 3);
            }
            if (const Json* a = g.find("alphaMode"); a != nullptr) {
                require(a->type == Json::Type::String &&
                        (a->text == "OPAQUE" || a->text == "MASK" || a->text == "BLEND"));
                material.alphaMode = a->text;
            }
            material.alphaCutoff = number_or(g, "alphaCutoff", 0.5);
            if (const Json* d = g.find("doubleSided"); d != nullptr) {
                require(d->type == Json::Type::Bool && !d->boolean);
            }
        }

        // The arrays, their capacity reused: resize() of an equal size touches nothing.
        MeshData& m = out.mesh;
        m.positions.resize(n);
        m.normals.resize(n);
        m.uvs.resize(n);
        m.tangents.clear();
        m.indices.resize(corners);
        // Two halves on two threads (each pread is a copy out of the page cache, as a plain read
        // is, and each half checks or converts its blocks while they are in cache): positions and
        // indices on a worker, normals and texture coordinates here. A Decline thrown by either
        // comes out of get() or here, after both have finished with the arrays.
        const auto positions_and_indices = [&] {
            file.read(m.positions.data(), n * sizeof(glm::vec3), positions.offset);
            require(finite(&m.positions.data()->x, 3 * n)); // tinygltf's path names the vertex
            if (indices) {
                const auto limit = static_cast<std::uint32_t>(n);
                std::uint32_t* to = m.indices.data();
                if (indices->component == component_u32) {
                    for (std::uint64_t first = 0; first < corners; first += block) {
                        const std::uint64_t count = std::min<std::uint64_t>(block, corners - first);
                        file.read(to + first, count * 4, indices->offset + first * 4);
                        require(below(to + first, count, limit)); // tinygltf's path names it
                    }
                } else {
                    const std::size_t bytes = indices->component == component_u16 ? 2 : 1;
                    std::vector<unsigned char> raw(block * bytes);
                    for (std::uint64_t first = 0; first < corners; first += block) {
                        const std::uint64_t count = std::min<std::uint64_t>(block, corners - first);
                        file.read(raw.data(), count * bytes, indices->offset + first * bytes);
                        for (std::uint64_t i = 0; i < count; ++i) {
                            std::uint32_t v = raw[i * bytes];
                            if (bytes == 2) {
                                v |= std::uint32_t{raw[i * bytes + 1]} << 8;
                            }
                            require(v < limit);
                            to[first + i] = v;
                        }
                    }
                }
            } else {
                for (std::uint64_t i = 0; i < corners; ++i) {
                    m.indices[i] = static_cast<std::uint32_t>(i);
                }
            }
        };
        std::future<void> worker;
        try {
            worker = std::async(std::launch::async, positions_and_indices);
        } catch (const std::system_error&) {
            positions_and_indices(); // no thread to be had: one half after the other
        }
        try {
            for (std::uint64_t first = 0; first < n; first += block) {
                const std::uint64_t count = std::min<std::uint64_t>(block, n - first);
                glm::vec3* to = m.normals.data() + first;
                file.read(to, count * sizeof(glm::vec3),
                          normals.offset + first * sizeof(glm::vec3));
                normalise(&to->x, count);
            }
            if (uvs) {
                for (std::uint64_t first = 0; first < n; first += block) {
                    const std::uint64_t count = std::min<std::uint64_t>(block, n - first);
                    glm::vec2* to = m.uvs.data() + first;
                    file.read(to, count * sizeof(glm::vec2),
                              uvs->offset + first * sizeof(glm::vec2));
                    flip_v(&to->x, count);
                    require(finite(&to->x, 2 * count)); // tinygltf's path names the vertex
                }
            } else {
                std::fill(m.uvs.begin(), m.uvs.end(), glm::vec2(0.0f, 1.0f));
            }
        } catch (...) {
            if (worker.valid()) {
                worker.wait();
            }
            throw;
        }
        if (worker.valid()) {
            worker.get();
        }
        tinygltf::Model only_material;
        if (material_index >= 0) {
            only_material.materials.resize(static_cast<std::size_t>(material_index) + 1);
            only_material.materials.back() = std::move(material);
        }
        Reader reader(only_material, path);
        out.materials.assign(1, reader.material_only(material_index));
        out.parts.assign(1, MeshPart{0, static_cast<std::uint32_t>(corners), 0});
        out.warnings.clear();
        return true;
    } catch (const Decline&) {
        return false;
    }
}

} // namespace orrery::geometry::gltf
