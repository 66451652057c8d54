// Wavefront OBJ: enough of it to exchange triangle meshes with other tools.
#include <orrery/geometry/model_file.hpp>

#include <charconv>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include <glm/geometric.hpp>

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

struct Corner {
    std::int64_t v = 0;
    std::int64_t vt = -1; // -1: absent
    std::int64_t vn = -1;
    bool operator==(const Corner&) const = default;
};

struct CornerHash {
    std::size_t operator()(const Corner& c) const noexcept {
        const auto h = static_cast<std::uint64_t>(c.v) * 0x9E3779B97F4A7C15ull ^
                       static_cast<std::uint64_t>(c.vt + 1) * 0xC2B2AE3D27D4EB4Full ^
                       static_cast<std::uint64_t>(c.vn + 1) * 0x165667B19E3779F9ull;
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

} // namespace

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

Result<MeshData> parse_obj(std::string_view content, const std::string& file) {
    text::Lines lines(content);
    std::vector<glm::vec3> v;
    std::vector<glm::vec2> vt;
    std::vector<glm::vec3> vn;
    std::unordered_map<Corner, std::uint32_t, CornerHash> corners;
    std::vector<Corner> vertex_corner; // per output vertex
    MeshData mesh;
    std::vector<Corner> face;
    auto fail = [&](std::string message) { return Error{file, lines.line(), std::move(message)}; };
    while (const auto raw = lines.next()) {
        std::string_view rest = *raw;
        if (const auto hash = rest.find('#'); hash != std::string_view::npos) {
            rest = rest.substr(0, hash);
        }
        const std::string_view tag = text::next_word(rest);
        if (tag.empty() || tag == "o" || tag == "g" || tag == "s" || tag == "usemtl" ||
            tag == "mtllib" || tag == "l" || tag == "p") {
            continue;
        }
        if (tag == "v" || tag == "vn" || tag == "vt") {
            float x[4] = {0.0f, 0.0f, 0.0f, 1.0f};
            const int minimum = tag == "vt" ? 1 : 3;
            const int maximum = tag == "vn" ? 3 : (tag == "vt" ? 3 : 4);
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
            if (count < minimum) {
                return fail("'" + std::string(tag) + "' needs at least " + std::to_string(minimum) +
                            " numbers, got " + std::to_string(count));
            }
            if (tag == "v") {
                v.emplace_back(x[0], x[1], x[2]);
            } else if (tag == "vt") {
                vt.emplace_back(x[0], count >= 2 ? x[1] : 0.0f);
            } else {
                vn.emplace_back(x[0], x[1], x[2]);
            }
            continue;
        }
        if (tag != "f") {
            return fail("unsupported OBJ statement " + text::quote(tag));
        }
        face.clear();
        for (std::string_view token = text::next_word(rest); !token.empty();
             token = text::next_word(rest)) {
            Corner c;
            const std::size_t s1 = token.find('/');
            const std::string_view a = token.substr(0, s1);
            if (auto err = resolve(a, v.size(), "position", c.v)) {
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
            face.push_back(c);
        }
        if (face.size() < 3) {
            return fail("face needs at least 3 corners, got " + std::to_string(face.size()));
        }
        std::uint32_t ids[3] = {0, 0, 0};
        for (std::size_t k = 0; k < face.size(); ++k) {
            auto [it, inserted] =
                corners.try_emplace(face[k], static_cast<std::uint32_t>(mesh.positions.size()));
            if (inserted) {
                if (mesh.positions.size() == std::numeric_limits<std::uint32_t>::max()) {
                    return fail("too many distinct vertices for 32-bit indices");
                }
                mesh.positions.push_back(v[static_cast<std::size_t>(face[k].v)]);
                mesh.uvs.push_back(face[k].vt >= 0 ? vt[static_cast<std::size_t>(face[k].vt)]
                                                   : glm::vec2(0.0f));
                mesh.normals.push_back(face[k].vn >= 0 ? vn[static_cast<std::size_t>(face[k].vn)]
                                                       : glm::vec3(0.0f));
                vertex_corner.push_back(face[k]);
            }
            // Fan triangulation: (0, k-1, k).
            if (k == 0) {
                ids[0] = it->second;
            } else if (k == 1) {
                ids[1] = it->second;
            } else {
                ids[2] = it->second;
                mesh.indices.insert(mesh.indices.end(), {ids[0], ids[1], ids[2]});
                ids[1] = ids[2];
            }
        }
    }
    // An "aligned" file, every corner i/i/i over equally long v, vt and vn lists (what
    // format_obj writes), keeps its vertex order and unused vertices: an exact round trip.
    bool aligned = !vertex_corner.empty() && v.size() == vt.size() && v.size() == vn.size();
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
        return mesh;
    }
    // Corners without a normal: area-weighted face normals summed per position.
    bool missing = false;
    for (const Corner& c : vertex_corner) {
        missing = missing || c.vn < 0;
    }
    if (missing) {
        std::vector<glm::vec3> sum(v.size(), glm::vec3(0.0f));
        for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
            const glm::vec3& a = mesh.positions[mesh.indices[k]];
            const glm::vec3 n = glm::cross(mesh.positions[mesh.indices[k + 1]] - a,
                                           mesh.positions[mesh.indices[k + 2]] - a);
            for (std::size_t c = 0; c < 3; ++c) {
                sum[static_cast<std::size_t>(vertex_corner[mesh.indices[k + c]].v)] += n;
            }
        }
        for (std::size_t i = 0; i < vertex_corner.size(); ++i) {
            if (vertex_corner[i].vn >= 0) {
                continue;
            }
            const glm::vec3 n = sum[static_cast<std::size_t>(vertex_corner[i].v)];
            const float len = glm::length(n);
            if (!(len > 0.0f) || !std::isfinite(len)) {
                return Error{file, 0,
                             "position " + std::to_string(vertex_corner[i].v + 1) +
                                 " has no normal and its faces have no area to derive one"};
            }
            mesh.normals[i] = n / len;
        }
    }
    return mesh;
}

} // namespace orrery::geometry
