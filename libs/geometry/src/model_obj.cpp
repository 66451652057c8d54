// Wavefront OBJ: read as Blender, 3ds Max, Maya and the web write it (polygons, materials, groups,
// smoothing groups, continuation lines), written as the subset Orrery exchanges. docs/formats.md
// lists what is read, what is ignored and what is an error.
#include <orrery/geometry/model_file.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "obj.hpp"
#include "polygon.hpp"
#include "text.hpp"

namespace orrery::geometry {

namespace {

char* put_line(char* p, const char* tag, const float* v, int n) {
    while (*tag != '\0') {
        *p++ = *tag++;
    }
    for (int k = 0; k < n; ++k) {
        *p++ = ' ';
        p = std::to_chars(p, p + 32, v[k]).ptr;
    }
    *p++ = '\n';
    return p;
}

// One face corner: 0-based position, texture coordinate and normal (-1: absent), and the
// smoothing key of a corner without a normal (0 for corners with one, which never smooth).
struct Corner {
    std::int64_t v = 0;
    std::int64_t vt = -1;
    std::int64_t vn = -1;
    std::int64_t smooth = 0;
    bool operator==(const Corner&) const = default;
};

struct CornerHash {
    std::size_t operator()(const Corner& c) const noexcept {
        const auto h = static_cast<std::uint64_t>(c.v) * 0x9E3779B97F4A7C15ull ^
                       static_cast<std::uint64_t>(c.vt + 1) * 0xC2B2AE3D27D4EB4Full ^
                       static_cast<std::uint64_t>(c.vn + 1) * 0x165667B19E3779F9ull ^
                       static_cast<std::uint64_t>(c.smooth) * 0xD6E8FEB86659FD93ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

// A position and a smoothing key: the corners whose normals are averaged together.
struct SmoothKey {
    std::int64_t v = 0;
    std::int64_t smooth = 0;
    bool operator==(const SmoothKey&) const = default;
};

struct SmoothKeyHash {
    std::size_t operator()(const SmoothKey& k) const noexcept {
        const auto h = static_cast<std::uint64_t>(k.v) * 0x9E3779B97F4A7C15ull ^
                       static_cast<std::uint64_t>(k.smooth) * 0xC2B2AE3D27D4EB4Full;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

// Resolves a 1-based or negative (relative) OBJ index against `count` elements.
std::optional<std::string> resolve(std::string_view token, std::size_t count, const char* what,
                                   std::int64_t& out) {
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size() || token.empty()) {
        return std::string("expected a ") + what + " index, got " + text::quote(token);
    }
    const auto n = static_cast<std::int64_t>(count);
    if (value == 0 || value > n || value < -n) {
        return std::string(what) + " index " + std::string(token) + " is out of range (" +
               std::to_string(count) + " so far)";
    }
    out = value > 0 ? value - 1 : n + value;
    return std::nullopt;
}

// Yields the logical lines of an OBJ: a line ending in `\` continues on the next one. line() is
// the physical line a logical line starts on.
class LogicalLines {
public:
    explicit LogicalLines(std::string_view text) : lines_(text) {}
    std::optional<std::string_view> next() {
        auto raw = lines_.next();
        if (!raw) {
            return std::nullopt;
        }
        first_ = lines_.line();
        if (!continues(*raw)) {
            return raw;
        }
        joined_.clear();
        while (raw && continues(*raw)) {
            const std::string_view body = text::trim(*raw);
            joined_.append(body.substr(0, body.size() - 1));
            joined_ += ' ';
            raw = lines_.next();
        }
        if (raw) {
            joined_.append(*raw);
        }
        return std::string_view(joined_);
    }
    [[nodiscard]] int line() const noexcept { return first_; }
    [[nodiscard]] int last_line() const noexcept { return lines_.line(); }

private:
    static bool continues(std::string_view raw) {
        const std::string_view t = text::trim(raw);
        return !t.empty() && t.back() == '\\' && t.find('#') == std::string_view::npos;
    }
    text::Lines lines_;
    std::string joined_;
    int first_ = 0;
};

bool ignored_statement(std::string_view tag) {
    // Lines, points and free-form geometry (not drawn), grouping and display attributes.
    static constexpr std::string_view ignored[] = {
        "o",      "g",      "l",          "p",         "vp",    "cstype",   "deg",      "bmat",
        "step",   "curv",   "curv2",      "surf",      "parm",  "trim",     "hole",     "scrv",
        "sp",     "end",    "con",        "mg",        "bevel", "c_interp", "d_interp", "lod",
        "maplib", "usemap", "shadow_obj", "trace_obj", "ctech", "stech",    "call",     "csh"};
    for (std::string_view t : ignored) {
        if (tag == t) {
            return true;
        }
    }
    return false;
}

// The angle at `a` of triangle (a, b, c), in radians.
double corner_angle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a;
    const glm::dvec3 e2 = c - a;
    return std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
}

} // namespace

void detail::add_warning(std::vector<Error>& warnings, Error warning) {
    constexpr std::size_t cap = 100;
    if (warnings.size() < cap) {
        warnings.push_back(std::move(warning));
    } else if (warnings.size() == cap) {
        warnings.push_back(Error{warning.file, 0, "further warnings are not shown"});
    }
}

std::string format_obj(const MeshData& mesh) {
    const std::size_t n = mesh.vertex_count();
    const std::size_t t = mesh.triangle_count();
    std::string out;
    out.resize(64 + n * (3 * 16 + 4 + 2 * 16 + 4 + 3 * 16 + 4) + t * (2 + 3 * 34));
    char* p = out.data();
    const std::string header = "# orrery geometry: " + std::to_string(n) + " vertices, " +
                               std::to_string(t) + " triangles\n";
    p = std::copy(header.begin(), header.end(), p);
    for (std::size_t i = 0; i < n; ++i) {
        p = put_line(p, "v", &mesh.positions[i].x, 3);
    }
    for (std::size_t i = 0; i < n; ++i) {
        p = put_line(p, "vt", &mesh.uvs[i].x, 2);
    }
    for (std::size_t i = 0; i < n; ++i) {
        p = put_line(p, "vn", &mesh.normals[i].x, 3);
    }
    for (std::size_t k = 0; k < t; ++k) {
        *p++ = 'f';
        for (int c = 0; c < 3; ++c) {
            const std::uint64_t index =
                std::uint64_t{mesh.indices[3 * k + static_cast<std::size_t>(c)]} + 1;
            *p++ = ' ';
            for (int a = 0; a < 3; ++a) {
                if (a > 0) {
                    *p++ = '/';
                }
                p = std::to_chars(p, p + 20, index).ptr;
            }
        }
        *p++ = '\n';
    }
    out.resize(static_cast<std::size_t>(p - out.data()));
    return out;
}

Result<detail::ObjParse> detail::parse_obj_text(std::string_view content, const std::string& file) {
    LogicalLines lines(content);
    detail::ObjParse result;
    ModelData& model = result.model;
    MeshData& mesh = model.mesh;
    std::vector<glm::vec3> v;
    std::vector<glm::vec2> vt;
    std::vector<glm::vec3> vn;
    std::vector<char> vn_usable; // per vn: not of zero length
    std::unordered_map<Corner, std::uint32_t, CornerHash> corners;
    std::vector<Corner> vertex_corner; // per output vertex
    std::vector<int> vertex_line;      // per output vertex: the line of the face that made it
    std::unordered_map<std::string, std::uint32_t> material_index;
    std::vector<std::vector<std::uint32_t>> material_triangles; // per material
    std::vector<std::uint32_t> use_order;                       // materials by first face
    constexpr auto no_material = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t material = no_material;
    std::int64_t smooth = 0; // before any `s`: smooth (documented), key 0
    bool smooth_off = false;
    std::int64_t faces = 0;
    std::size_t lines_and_points = 0;
    bool any_statement = false;
    std::vector<Corner> face;
    std::vector<glm::vec3> face_points;
    std::vector<std::uint32_t> face_triangles;
    std::vector<std::uint32_t> face_ids;
    auto fail = [&](std::string message) { return Error{file, lines.line(), std::move(message)}; };

    const auto use_material = [&](std::string name) {
        auto [it, inserted] =
            material_index.try_emplace(name, static_cast<std::uint32_t>(model.materials.size()));
        if (inserted) {
            Material m;
            m.name = std::move(name);
            model.materials.push_back(std::move(m));
            material_triangles.emplace_back();
            result.material_lines.push_back(lines.line());
        }
        material = it->second;
    };

    while (const auto raw = lines.next()) {
        std::string_view rest = *raw;
        if (const auto hash = rest.find('#'); hash != std::string_view::npos) {
            rest = rest.substr(0, hash);
        }
        const std::string_view tag = text::next_word(rest);
        if (tag.empty()) {
            continue;
        }
        any_statement = true;
        if (tag == "v" || tag == "vn" || tag == "vt") {
            float x[8] = {0, 0, 0, 0, 0, 0, 0, 0};
            const int maximum = tag == "v" ? 7 : 3;
            int count = 0;
            for (std::string_view token = text::next_word(rest); !token.empty();
                 token = text::next_word(rest)) {
                if (count == maximum) {
                    return fail("'" + std::string(tag) + "' has more than " +
                                std::to_string(maximum) + " numbers");
                }
                if (auto err = text::parse_float(token, x[count])) {
                    return fail("'" + std::string(tag) + "': " + *err);
                }
                ++count;
            }
            if (tag == "v") {
                // x y z, x y z w (w is for rational curves: ignored), x y z r g b (a vertex
                // colour, as MeshLab and scanners write it: ignored).
                if (count != 3 && count != 4 && count != 6) {
                    return fail(
                        "'v' takes 3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b), got " +
                        std::to_string(count));
                }
                v.emplace_back(x[0], x[1], x[2]);
            } else if (tag == "vt") {
                if (count < 1) {
                    return fail("'vt' needs at least 1 number, got 0");
                }
                vt.emplace_back(x[0], count >= 2 ? x[1] : 0.0f); // w: for 3D textures, ignored
            } else {
                if (count != 3) {
                    return fail("'vn' takes 3 numbers, got " + std::to_string(count));
                }
                glm::vec3 n(x[0], x[1], x[2]);
                const float length2 = glm::dot(n, n);
                // Exporters round to 4-6 digits: make such normals unit again. Unit ones (what
                // format_obj writes) are kept bit for bit; zero ones count as absent.
                if (length2 > 0.0f && std::abs(length2 - 1.0f) > 1e-5f) {
                    n /= std::sqrt(length2);
                }
                vn.push_back(n);
                vn_usable.push_back(length2 > 0.0f && std::isfinite(length2) ? 1 : 0);
            }
            continue;
        }
        if (tag == "f") {
            face.clear();
            for (std::string_view token = text::next_word(rest); !token.empty();
                 token = text::next_word(rest)) {
                Corner c;
                const std::size_t s1 = token.find('/');
                if (auto err = resolve(token.substr(0, s1), v.size(), "position", c.v)) {
                    return fail("face: " + *err);
                }
                if (s1 != std::string_view::npos) {
                    const std::size_t s2 = token.find('/', s1 + 1);
                    const std::string_view b =
                        token.substr(s1 + 1, s2 == token.npos ? token.npos : s2 - s1 - 1);
                    if (!b.empty()) {
                        if (auto err = resolve(b, vt.size(), "texture coordinate", c.vt)) {
                            return fail("face: " + *err);
                        }
                    }
                    if (s2 != std::string_view::npos) {
                        if (auto err = resolve(token.substr(s2 + 1), vn.size(), "normal", c.vn)) {
                            return fail("face: " + *err);
                        }
                    } else if (b.empty()) {
                        return fail("face: malformed corner " + text::quote(token));
                    }
                }
                if (c.vn >= 0 && vn_usable[static_cast<std::size_t>(c.vn)] == 0) {
                    c.vn = -1; // a zero normal: derived from the faces instead
                }
                if (c.vn < 0) {
                    c.smooth = smooth_off ? -(faces + 1) : smooth; // s off: this face alone
                }
                face.push_back(c);
            }
            if (face.size() < 3) {
                return fail("face needs at least 3 corners, got " + std::to_string(face.size()));
            }
            ++faces;
            face_points.clear();
            for (const Corner& c : face) {
                face_points.push_back(v[static_cast<std::size_t>(c.v)]);
            }
            face_triangles.clear();
            const auto how =
                detail::triangulate_polygon(face_points.data(), face.size(), face_triangles);
            if (how == detail::Triangulation::Fallback && face.size() > 3) {
                detail::add_warning(model.warnings,
                                    fail("face of " + std::to_string(face.size()) +
                                         " corners has no area or crosses itself; "
                                         "triangulated as well as it goes (partly a fan)"));
            }
            face_ids.clear();
            for (const Corner& c : face) {
                auto [it, inserted] =
                    corners.try_emplace(c, static_cast<std::uint32_t>(mesh.positions.size()));
                if (inserted) {
                    if (mesh.positions.size() == std::numeric_limits<std::uint32_t>::max()) {
                        return fail("too many distinct vertices for 32-bit indices");
                    }
                    mesh.positions.push_back(v[static_cast<std::size_t>(c.v)]);
                    mesh.uvs.push_back(c.vt >= 0 ? vt[static_cast<std::size_t>(c.vt)]
                                                 : glm::vec2(0.0f));
                    mesh.normals.push_back(c.vn >= 0 ? vn[static_cast<std::size_t>(c.vn)]
                                                     : glm::vec3(0.0f));
                    vertex_corner.push_back(c);
                    vertex_line.push_back(lines.line());
                }
                face_ids.push_back(it->second);
            }
            if (material == no_material) {
                use_material(""); // faces before any usemtl: the default material
            }
            std::vector<std::uint32_t>& out = material_triangles[material];
            if (out.empty()) {
                use_order.push_back(material);
            }
            if (out.size() + face_triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
                return fail("too many triangles for 32-bit indices");
            }
            for (const std::uint32_t k : face_triangles) {
                out.push_back(face_ids[k]);
            }
            continue;
        }
        if (tag == "s") {
            const std::string_view arg = text::trim(rest);
            std::uint64_t group = 0;
            if (arg == "off") {
                smooth_off = true;
            } else if (!text::parse_uint(arg, group)) {
                smooth_off = group == 0;
                smooth = static_cast<std::int64_t>(
                    std::min<std::uint64_t>(group, std::numeric_limits<std::int64_t>::max()));
            } else {
                return fail("'s' takes a smoothing group number or 'off', got " + text::quote(arg));
            }
            continue;
        }
        if (tag == "usemtl") {
            use_material(std::string(text::trim(rest))); // names may hold spaces; "" = default
            continue;
        }
        if (tag == "mtllib") {
            const std::string_view names = text::trim(rest);
            if (names.empty()) {
                return fail("'mtllib' needs a file name");
            }
            result.mtllibs.push_back({std::string(names), lines.line()});
            continue;
        }
        if (tag == "l" || tag == "p") {
            ++lines_and_points;
        }
        if (!ignored_statement(tag)) {
            return fail("unsupported OBJ statement " + text::quote(tag));
        }
    }
    if (!any_statement) {
        return Error{file, 1, "empty OBJ file: no vertices and no faces"};
    }
    if (faces == 0) {
        return Error{file, lines.last_line(),
                     "no faces: " + std::to_string(v.size()) + " vertices but no 'f' statement" +
                         (lines_and_points > 0 ? " (lines and points are not drawn)" : "")};
    }

    // Draw order: one run of triangles per material, materials in the order faces first use them
    // (so each material is one draw); within a material the file's order.
    std::vector<Material> materials;
    std::vector<int> material_lines;
    for (const std::uint32_t m : use_order) {
        const auto first = static_cast<std::uint32_t>(mesh.indices.size());
        mesh.indices.insert(mesh.indices.end(), material_triangles[m].begin(),
                            material_triangles[m].end());
        model.parts.push_back(
            MeshPart{.first_index = first,
                     .index_count = static_cast<std::uint32_t>(mesh.indices.size()) - first,
                     .material = static_cast<std::uint32_t>(materials.size())});
        materials.push_back(std::move(model.materials[m]));
        material_lines.push_back(result.material_lines[m]);
    }
    model.materials = std::move(materials);
    result.material_lines = std::move(material_lines);

    // An "aligned" file, every corner i/i/i over equally long v, vt and vn lists (what
    // format_obj writes), keeps its vertex order and unused vertices: an exact round trip.
    bool aligned = v.size() == vt.size() && v.size() == vn.size();
    for (std::size_t i = 0; aligned && i < vertex_corner.size(); ++i) {
        const Corner& c = vertex_corner[i];
        aligned = c.vt == c.v && c.vn == c.v;
    }
    if (aligned) {
        for (std::uint32_t& index : mesh.indices) {
            index = static_cast<std::uint32_t>(vertex_corner[index].v);
        }
        mesh.positions = std::move(v);
        mesh.uvs = std::move(vt);
        mesh.normals = std::move(vn);
        return result;
    }

    // Corners without a normal: the angle-weighted sum of the normals of the triangles around
    // their position within their smoothing group (a flat face is a group of its own).
    std::unordered_map<SmoothKey, std::uint32_t, SmoothKeyHash> slots;
    std::vector<std::uint32_t> vertex_slot(vertex_corner.size(), no_material);
    for (std::size_t i = 0; i < vertex_corner.size(); ++i) {
        const Corner& c = vertex_corner[i];
        if (c.vn < 0) {
            const auto [it, inserted] = slots.try_emplace(SmoothKey{c.v, c.smooth},
                                                          static_cast<std::uint32_t>(slots.size()));
            vertex_slot[i] = it->second;
        }
    }
    if (slots.empty()) {
        return result;
    }
    std::vector<glm::dvec3> sum(slots.size(), glm::dvec3(0.0));
    for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
        const std::uint32_t id[3] = {mesh.indices[k], mesh.indices[k + 1], mesh.indices[k + 2]};
        if (vertex_slot[id[0]] == no_material && vertex_slot[id[1]] == no_material &&
            vertex_slot[id[2]] == no_material) {
            continue;
        }
        const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[id[0]]),
                                 glm::dvec3(mesh.positions[id[1]]),
                                 glm::dvec3(mesh.positions[id[2]])};
        const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        const double length = glm::length(n);
        if (!(length > 0.0) || !std::isfinite(length)) {
            continue; // no area, no direction
        }
        for (int c = 0; c < 3; ++c) {
            if (vertex_slot[id[c]] != no_material) {
                sum[vertex_slot[id[c]]] +=
                    corner_angle(p[c], p[(c + 1) % 3], p[(c + 2) % 3]) * (n / length);
            }
        }
    }
    for (std::size_t i = 0; i < vertex_corner.size(); ++i) {
        if (vertex_slot[i] == no_material) {
            continue;
        }
        const glm::dvec3 n = sum[vertex_slot[i]];
        const double length = glm::length(n);
        if (!(length > 0.0) || !std::isfinite(length)) {
            return Error{file, vertex_line[i],
                         "position " + std::to_string(vertex_corner[i].v + 1) +
                             " has no normal and its faces have no area to derive one"};
        }
        mesh.normals[i] = glm::vec3(n / length);
    }
    return result;
}

Result<ModelData> parse_obj_model(std::string_view text, const std::string& file_name) {
    auto parsed = detail::parse_obj_text(text, file_name);
    if (!parsed) {
        return parsed.error();
    }
    return std::move(parsed->model);
}

Result<MeshData> parse_obj(std::string_view text, const std::string& file_name) {
    auto parsed = detail::parse_obj_text(text, file_name);
    if (!parsed) {
        return parsed.error();
    }
    return std::move(parsed->model.mesh);
}

} // namespace orrery::geometry
