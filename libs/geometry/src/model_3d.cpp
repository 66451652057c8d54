// The .3d model format (docs/formats.md) and the extension dispatch of read_model/write_model.
#include <orrery/geometry/model_file.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>

#include "detail.hpp"
#include "text.hpp"

namespace orrery::geometry {

namespace {

constexpr std::string_view magic = "orrery-3d";
constexpr std::uint64_t version = 1;

// Appends the shortest round-trip text of each float, separated by spaces.
char* put_floats(char* p, const float* v, int n) {
    for (int k = 0; k < n; ++k) {
        if (k > 0) {
            *p++ = ' ';
        }
        // -0 and 0 are written as they are; from_chars reads both back bit for bit.
        p = std::to_chars(p, p + 32, v[k]).ptr;
    }
    *p++ = '\n';
    return p;
}

Error at(const std::string& file, int line, std::string message) {
    return Error{file, line, std::move(message)};
}

// Parses exactly `n` blank-separated floats from `line` (fast path: from_chars straight on the
// line). Returns an explanation on failure.
std::optional<std::string> floats_from(std::string_view line, float* out, int n) {
    const char* p = line.data();
    const char* end = p + line.size();
    for (int k = 0; k < n; ++k) {
        while (p < end && text::is_blank(*p)) {
            ++p;
        }
        const char* start = p;
        while (p < end && !text::is_blank(*p)) {
            ++p;
        }
        const std::string_view token(start, static_cast<std::size_t>(p - start));
        if (token.empty()) {
            return "expected " + std::to_string(n) + " numbers, got " + std::to_string(k);
        }
        if (auto err = text::parse_float(token, out[k])) {
            return err;
        }
    }
    while (p < end && text::is_blank(*p)) {
        ++p;
    }
    if (p != end) {
        return "expected " + std::to_string(n) + " numbers, got more";
    }
    return std::nullopt;
}

// Reads a header line `keyword COUNT`.
std::optional<Error> header_count(text::Lines& lines, const std::string& file,
                                  std::string_view keyword, std::uint64_t& out) {
    const auto line = lines.next();
    if (!line) {
        return at(file, lines.line() + 1,
                  "unexpected end of file, expected '" + std::string(keyword) + " COUNT'");
    }
    std::string_view rest = *line;
    const std::string_view word = text::next_word(rest);
    const std::string_view number = text::next_word(rest);
    if (word != keyword) {
        return at(file, lines.line(),
                  "expected '" + std::string(keyword) + " COUNT', got " + text::quote(*line));
    }
    if (auto err = text::parse_uint(number, out)) {
        return at(file, lines.line(), "bad " + std::string(keyword) + " count: " + *err);
    }
    if (!text::trim(rest).empty()) {
        return at(file, lines.line(),
                  "unexpected text after the " + std::string(keyword) +
                      " count: " + text::quote(text::trim(rest)));
    }
    if (out > std::numeric_limits<std::uint32_t>::max()) {
        return at(file, lines.line(),
                  std::string(keyword) + " count " + std::to_string(out) +
                      " is larger than 32-bit indices allow (4294967295)");
    }
    return std::nullopt;
}

} // namespace

ModelFormat model_format(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj") {
        return ModelFormat::Obj;
    }
    if (ext == ".gltf") {
        return ModelFormat::Gltf;
    }
    if (ext == ".glb") {
        return ModelFormat::Glb;
    }
    return ModelFormat::Orrery3d;
}

bool is_obj_path(const std::filesystem::path& path) {
    return model_format(path) == ModelFormat::Obj;
}

std::string format_3d(const MeshData& mesh) {
    const std::size_t n = mesh.vertex_count();
    const std::size_t t = mesh.triangle_count();
    const bool tangents = mesh.has_tangents();
    const std::string header = std::string(magic) + " " + std::to_string(version) + "\nvertices " +
                               std::to_string(n) + "\ntriangles " + std::to_string(t) +
                               "\nlayout position normal uv" + (tangents ? " tangent" : "") + "\n";
    // Upper bounds: a float needs at most 15 characters ("-1.2345678e-38"), an index 10.
    const std::size_t per_vertex = (tangents ? 12 : 8) * 16;
    std::string out;
    out.resize(header.size() + n * per_vertex + t * 33);
    char* p = out.data();
    p = std::copy(header.begin(), header.end(), p);
    for (std::size_t i = 0; i < n; ++i) {
        float v[12] = {mesh.positions[i].x,
                       mesh.positions[i].y,
                       mesh.positions[i].z,
                       mesh.normals[i].x,
                       mesh.normals[i].y,
                       mesh.normals[i].z,
                       mesh.uvs[i].x,
                       mesh.uvs[i].y,
                       0.0f,
                       0.0f,
                       0.0f,
                       0.0f};
        if (tangents) {
            v[8] = mesh.tangents[i].x;
            v[9] = mesh.tangents[i].y;
            v[10] = mesh.tangents[i].z;
            v[11] = mesh.tangents[i].w;
        }
        p = put_floats(p, v, tangents ? 12 : 8);
    }
    for (std::size_t k = 0; k < t; ++k) {
        for (int c = 0; c < 3; ++c) {
            if (c > 0) {
                *p++ = ' ';
            }
            p = std::to_chars(p, p + 11, mesh.indices[3 * k + static_cast<std::size_t>(c)]).ptr;
        }
        *p++ = '\n';
    }
    out.resize(static_cast<std::size_t>(p - out.data()));
    return out;
}

Result<MeshData> parse_3d(std::string_view content, const std::string& file) {
    text::Lines lines(content);
    const auto first = lines.next();
    if (!first || text::trim(*first).empty()) {
        return at(file, 1,
                  "empty file, expected the header '" + std::string(magic) + " " +
                      std::to_string(version) + "'");
    }
    {
        std::string_view rest = *first;
        const std::string_view word = text::next_word(rest);
        const std::string_view number = text::next_word(rest);
        if (word != magic) {
            return at(file, 1,
                      "not an orrery-3d model: expected '" + std::string(magic) + " " +
                          std::to_string(version) + "', got " + text::quote(*first));
        }
        std::uint64_t v = 0;
        if (text::parse_uint(number, v) || !text::trim(rest).empty()) {
            return at(file, 1,
                      "bad header: expected '" + std::string(magic) + " " +
                          std::to_string(version) + "', got " + text::quote(*first));
        }
        if (v != version) {
            return at(file, 1,
                      "unsupported orrery-3d version " + std::to_string(v) +
                          " (this reader knows version " + std::to_string(version) + ")");
        }
    }
    std::uint64_t vertex_count = 0;
    std::uint64_t triangle_count = 0;
    if (auto err = header_count(lines, file, "vertices", vertex_count)) {
        return *err;
    }
    if (auto err = header_count(lines, file, "triangles", triangle_count)) {
        return *err;
    }
    const int triangle_line = lines.line();
    bool tangents = false;
    {
        const auto line = lines.next();
        if (!line) {
            return at(file, lines.line() + 1, "unexpected end of file, expected 'layout ...'");
        }
        const std::string_view layout = text::trim(*line);
        if (layout == "layout position normal uv tangent") {
            tangents = true;
        } else if (layout != "layout position normal uv") {
            return at(file, lines.line(),
                      "expected 'layout position normal uv' or 'layout position normal uv "
                      "tangent', got " +
                          text::quote(layout));
        }
    }
    if (triangle_count * 3 > std::numeric_limits<std::uint32_t>::max()) {
        return at(file, triangle_line,
                  "triangle count " + std::to_string(triangle_count) +
                      " needs more than 4294967295 indices");
    }

    // Memory follows what the file really holds: a vertex line needs at least 16 (24) bytes and
    // a triangle line 6, so a huge count in a short file ends in an error where the file runs
    // out, without allocating for the count first.
    MeshData mesh;
    const auto n = static_cast<std::size_t>(vertex_count);
    const auto reserve = static_cast<std::size_t>(
        std::min<std::uint64_t>(vertex_count, lines.remaining_bytes() / (tangents ? 24 : 16) + 1));
    mesh.positions.reserve(reserve);
    mesh.normals.reserve(reserve);
    mesh.uvs.reserve(reserve);
    if (tangents) {
        mesh.tangents.reserve(reserve);
    }
    const int per_vertex = tangents ? 12 : 8;
    for (std::size_t i = 0; i < n; ++i) {
        const auto line = lines.next();
        if (!line) {
            return at(file, lines.line() + 1,
                      "unexpected end of file, expected vertex " + std::to_string(i + 1) + " of " +
                          std::to_string(n));
        }
        float v[12];
        if (auto err = floats_from(*line, v, per_vertex)) {
            return at(file, lines.line(), "vertex " + std::to_string(i + 1) + ": " + *err);
        }
        mesh.positions.emplace_back(v[0], v[1], v[2]);
        mesh.normals.emplace_back(v[3], v[4], v[5]);
        mesh.uvs.emplace_back(v[6], v[7]);
        if (tangents) {
            mesh.tangents.emplace_back(v[8], v[9], v[10], v[11]);
        }
    }
    mesh.indices.reserve(3 * static_cast<std::size_t>(std::min<std::uint64_t>(
                                 triangle_count, lines.remaining_bytes() / 6 + 1)));
    for (std::size_t k = 0; k < triangle_count; ++k) {
        const auto line = lines.next();
        if (!line) {
            return at(file, lines.line() + 1,
                      "unexpected end of file, expected triangle " + std::to_string(k + 1) +
                          " of " + std::to_string(triangle_count));
        }
        std::string_view rest = *line;
        for (int c = 0; c < 3; ++c) {
            const std::string_view token = text::next_word(rest);
            std::uint64_t index = 0;
            if (token.empty()) {
                return at(file, lines.line(),
                          "triangle " + std::to_string(k + 1) + ": expected 3 indices, got " +
                              std::to_string(c));
            }
            if (auto err = text::parse_uint(token, index)) {
                return at(file, lines.line(), "triangle " + std::to_string(k + 1) + ": " + *err);
            }
            if (index >= vertex_count) {
                return at(file, lines.line(),
                          "triangle " + std::to_string(k + 1) + ": index " + std::to_string(index) +
                              " is out of range (" + std::to_string(vertex_count) + " vertices)");
            }
            mesh.indices.push_back(static_cast<std::uint32_t>(index));
        }
        if (!text::trim(rest).empty()) {
            return at(file, lines.line(),
                      "triangle " + std::to_string(k + 1) + ": expected 3 indices, got more");
        }
    }
    if (!lines.rest_is_blank()) {
        return at(file, lines.line() + 1,
                  "unexpected text after the last triangle (the header says " +
                      std::to_string(triangle_count) + " triangles)");
    }
    return mesh;
}

Result<MeshData> read_model(const std::filesystem::path& path) {
    const ModelFormat format = model_format(path);
    if (format == ModelFormat::Gltf || format == ModelFormat::Glb) {
        return Error{path.string(), 0,
                     "cannot read glTF here: geometry::read_model reads .3d and .obj models"};
    }
    std::string content;
    if (Status s = read_text_file(path, content, max_model_file_bytes); !s) {
        return s.error();
    }
    return format == ModelFormat::Obj ? parse_obj(content, path.string())
                                      : parse_3d(content, path.string());
}

Status write_model(const MeshData& mesh, const std::filesystem::path& path) {
    if (Status s = validate(mesh); !s) {
        return Error{path.string(), 0, "refusing to write an invalid mesh: " + s.error().message};
    }
    const ModelFormat format = model_format(path);
    std::string bytes;
    if (format == ModelFormat::Gltf || format == ModelFormat::Glb) {
        if (auto problem = detail::gltf_problem(mesh)) {
            return Error{path.string(), 0, "refusing to write glTF: " + *problem};
        }
        const GltfOptions options{.name = path.stem().string(),
                                  .generator = "Orrery " ORRERY_VERSION};
        bytes = format == ModelFormat::Glb ? format_glb(mesh, options) : format_gltf(mesh, options);
    } else if (format == ModelFormat::Obj) {
        if (mesh.triangle_count() == 0) {
            // An OBJ without faces does not read back (read_model refuses it): do not write one.
            return Error{path.string(), 0, "refusing to write an OBJ without triangles"};
        }
        bytes = format_obj(mesh);
    } else {
        bytes = format_3d(mesh);
    }
    if (bytes.size() > max_model_file_bytes) {
        return Error{path.string(), 0,
                     "refusing to write a model file of " + byte_size_text(bytes.size()) +
                         ": readers accept at most " + byte_size_text(max_model_file_bytes)};
    }
    return write_file_atomically(path, bytes);
}

} // namespace orrery::geometry
