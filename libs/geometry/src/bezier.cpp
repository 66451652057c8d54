#include <orrery/geometry/bezier.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "detail.hpp"
#include "text.hpp"

namespace orrery::geometry {

namespace {

// Splits a comma-separated line into its trimmed fields.
template <std::size_t N>
std::optional<std::string> split_fields(std::string_view line, std::array<std::string_view, N>& out,
                                        std::size_t& count) {
    count = 0;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        const std::string_view field = text::trim(
            line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
        if (count == N) {
            return "expected " + std::to_string(N) + " comma-separated values, got more";
        }
        out[count++] = field;
        if (comma == std::string_view::npos) {
            break;
        }
        start = comma + 1;
    }
    if (count != N) {
        return "expected " + std::to_string(N) + " comma-separated values, got " +
               std::to_string(count);
    }
    return std::nullopt;
}

Error at(const std::string& file, int line, std::string message) {
    return Error{file, line, std::move(message)};
}

// Reads a line holding one count; `what` names it in errors.
std::optional<Error> read_count(text::Lines& lines, const std::string& file, const char* what,
                                std::uint64_t& out) {
    const auto line = lines.next();
    if (!line) {
        return at(file, lines.line() + 1,
                  std::string("unexpected end of file, expected the ") + what);
    }
    if (auto err = text::parse_uint(text::trim(*line), out)) {
        return at(file, lines.line(), std::string("bad ") + what + ": " + *err);
    }
    return std::nullopt;
}

// Cubic Bernstein basis and its derivative at t.
void bernstein(double t, double b[4], double d[4]) {
    const double s = 1.0 - t;
    b[0] = s * s * s;
    b[1] = 3.0 * t * s * s;
    b[2] = 3.0 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3.0 * s * s;
    d[1] = 3.0 * s * s - 6.0 * t * s;
    d[2] = 6.0 * t * s - 3.0 * t * t;
    d[3] = 3.0 * t * t;
}

double patch_extent(const PatchSet& set, std::size_t patch) {
    glm::dvec3 lo(set.points[set.patches[patch][0]]);
    glm::dvec3 hi = lo;
    for (std::uint32_t k : set.patches[patch]) {
        lo = glm::min(lo, glm::dvec3(set.points[k]));
        hi = glm::max(hi, glm::dvec3(set.points[k]));
    }
    return glm::length(hi - lo);
}

// normalize(cross(du, dv)) when that is well-defined relative to the patch size.
bool unit_cross(const PatchSample& s, double tolerance, glm::dvec3& out) {
    const glm::dvec3 n = glm::cross(s.d_du, s.d_dv);
    const double len = glm::length(n);
    if (!(len > tolerance)) {
        return false;
    }
    out = n / len;
    return true;
}

constexpr double insets[] = {1e-4, 1e-3, 1e-2, 1e-1};

// The sample whose cross product gives the normal at (u, v): (u, v) itself, or the nearest inset.
PatchSample normal_sample(const PatchSet& set, std::size_t patch, double u, double v,
                          double tolerance, glm::dvec3& normal, bool& found) {
    PatchSample s = evaluate_patch(set, patch, u, v);
    found = unit_cross(s, tolerance, normal);
    for (std::size_t k = 0; !found && k < std::size(insets); ++k) {
        const double du = u + 2.0 * insets[k] * (0.5 - u);
        const double dv = v + 2.0 * insets[k] * (0.5 - v);
        PatchSample inset = evaluate_patch(set, patch, du, dv);
        if (unit_cross(inset, tolerance, normal)) {
            found = true;
            s.d_du = inset.d_du;
            s.d_dv = inset.d_dv;
        }
    }
    return s;
}

} // namespace

Result<PatchSet> parse_patches(std::string_view content, const std::string& file) {
    text::Lines lines(content);
    PatchSet set;
    std::uint64_t patch_count = 0;
    if (auto err = read_count(lines, file, "patch count", patch_count)) {
        return *err;
    }
    // Memory grows with what the file really holds (a patch line needs at least 32 bytes), so a
    // huge count in a short file ends in an error at the line where the file runs out.
    set.patches.reserve(static_cast<std::size_t>(
        std::min<std::uint64_t>(patch_count, lines.remaining_bytes() / 32 + 1)));
    std::vector<int> patch_lines;
    for (std::uint64_t p = 0; p < patch_count; ++p) {
        const auto line = lines.next();
        if (!line) {
            return at(file, lines.line() + 1,
                      "unexpected end of file, expected patch " + std::to_string(p + 1) + " of " +
                          std::to_string(patch_count));
        }
        patch_lines.push_back(lines.line());
        set.patches.emplace_back();
        std::array<std::string_view, 16> fields;
        std::size_t n = 0;
        if (auto err = split_fields(*line, fields, n)) {
            return at(file, lines.line(), "patch " + std::to_string(p + 1) + ": " + *err);
        }
        for (std::size_t k = 0; k < 16; ++k) {
            std::uint64_t index = 0;
            if (auto err = text::parse_uint(fields[k], index)) {
                return at(file, lines.line(), "patch " + std::to_string(p + 1) + ": " + *err);
            }
            if (index > std::numeric_limits<std::uint32_t>::max()) {
                return at(file, lines.line(),
                          "patch " + std::to_string(p + 1) + ": index " + std::to_string(index) +
                              " is too large");
            }
            set.patches.back()[k] = static_cast<std::uint32_t>(index);
        }
    }
    std::uint64_t point_count = 0;
    if (auto err = read_count(lines, file, "control point count", point_count)) {
        return *err;
    }
    set.points.reserve(static_cast<std::size_t>(
        std::min<std::uint64_t>(point_count, lines.remaining_bytes() / 6 + 1)));
    for (std::uint64_t i = 0; i < point_count; ++i) {
        const auto line = lines.next();
        if (!line) {
            return at(file, lines.line() + 1,
                      "unexpected end of file, expected control point " + std::to_string(i + 1) +
                          " of " + std::to_string(point_count));
        }
        glm::vec3& point = set.points.emplace_back();
        std::array<std::string_view, 3> fields;
        std::size_t n = 0;
        if (auto err = split_fields(*line, fields, n)) {
            return at(file, lines.line(), "control point " + std::to_string(i + 1) + ": " + *err);
        }
        for (int c = 0; c < 3; ++c) {
            if (auto err = text::parse_float(fields[static_cast<std::size_t>(c)], point[c])) {
                return at(file, lines.line(),
                          "control point " + std::to_string(i + 1) + ": " + *err);
            }
        }
    }
    if (!lines.rest_is_blank()) {
        return at(file, lines.line() + 1,
                  "unexpected text after the last control point (the counts say " +
                      std::to_string(point_count) + " points)");
    }
    for (std::size_t p = 0; p < set.patches.size(); ++p) {
        for (std::uint32_t index : set.patches[p]) {
            if (index >= point_count) {
                return at(file, patch_lines[p],
                          "patch " + std::to_string(p + 1) + ": control point index " +
                              std::to_string(index) + " is out of range (the file has " +
                              std::to_string(point_count) + " points)");
            }
        }
    }
    return set;
}

Result<PatchSet> read_patches(const std::filesystem::path& path) {
    std::string content;
    if (Status s = text::read_file(path, content); !s) {
        return s.error();
    }
    return parse_patches(content, path.string());
}

PatchSample evaluate_patch(const PatchSet& set, std::size_t patch, double u, double v) {
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    PatchSample s{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    const auto& idx = set.patches[patch];
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            const glm::dvec3 p(set.points[idx[static_cast<std::size_t>(4 * r + c)]]);
            s.position += bv[r] * bu[c] * p;
            s.d_du += bv[r] * du[c] * p;
            s.d_dv += dv[r] * bu[c] * p;
        }
    }
    return s;
}

glm::dvec3 patch_normal(const PatchSet& set, std::size_t patch, double u, double v) {
    const double extent = patch_extent(set, patch);
    glm::dvec3 normal(0.0, 0.0, 1.0);
    bool found = false;
    (void)normal_sample(set, patch, u, v, 1e-9 * extent * extent, normal, found);
    return found ? normal : glm::dvec3(0.0, 0.0, 1.0);
}

MeshSizes bezier_sizes(std::size_t patch_count, std::uint32_t level) {
    const std::uint64_t l = level;
    const auto n = static_cast<std::uint64_t>(patch_count);
    return {n * (l + 1) * (l + 1), n * 6 * l * l};
}

void tessellate_into(MeshData& out, const PatchSet& set, std::uint32_t level, Tangents tangents) {
    detail::require_at_least("tessellate", "level", level, 1);
    for (std::size_t p = 0; p < set.patches.size(); ++p) {
        for (std::uint32_t index : set.patches[p]) {
            if (index >= set.points.size()) {
                detail::fail("tessellate", "expected control point indices < " +
                                               std::to_string(set.points.size()) + ", got " +
                                               std::to_string(index) + " in patch " +
                                               std::to_string(p));
            }
        }
    }
    const MeshSizes sizes = bezier_sizes(set.patches.size(), level);
    detail::require_representable("tessellate", sizes);
    detail::resize(out, sizes, tangents);

    const std::uint32_t row = level + 1;
    // Basis tables per parameter step, shared by every patch.
    std::vector<std::array<double, 8>> basis(row);
    for (std::uint32_t k = 0; k <= level; ++k) {
        const double t = k == level ? 1.0 : static_cast<double>(k) / level;
        bernstein(t, basis[k].data(), basis[k].data() + 4);
    }
    std::vector<glm::dvec3> curve(std::size_t{4} * row); // row r of the patch evaluated along u
    std::vector<glm::dvec3> curve_du(std::size_t{4} * row);
    const float inv = 1.0f / static_cast<float>(level);
    std::uint32_t* idx = out.indices.data();
    for (std::size_t p = 0; p < set.patches.size(); ++p) {
        const auto& cp = set.patches[p];
        const double extent = patch_extent(set, p);
        const double tolerance = 1e-9 * extent * extent;
        for (int r = 0; r < 4; ++r) {
            for (std::uint32_t i = 0; i <= level; ++i) {
                glm::dvec3 q(0.0);
                glm::dvec3 dq(0.0);
                for (int c = 0; c < 4; ++c) {
                    const glm::dvec3 pt(set.points[cp[static_cast<std::size_t>(4 * r + c)]]);
                    q += basis[i][static_cast<std::size_t>(c)] * pt;
                    dq += basis[i][static_cast<std::size_t>(4 + c)] * pt;
                }
                curve[static_cast<std::size_t>(r) * row + i] = q;
                curve_du[static_cast<std::size_t>(r) * row + i] = dq;
            }
        }
        const auto first = static_cast<std::uint32_t>(p * std::size_t{row} * row);
        for (std::uint32_t j = 0; j <= level; ++j) {     // grid axis 2: v
            for (std::uint32_t i = 0; i <= level; ++i) { // grid axis 1: u
                PatchSample s{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
                for (std::size_t r = 0; r < 4; ++r) {
                    s.position += basis[j][r] * curve[r * row + i];
                    s.d_du += basis[j][r] * curve_du[r * row + i];
                    s.d_dv += basis[j][4 + r] * curve[r * row + i];
                }
                glm::dvec3 normal(0.0, 0.0, 1.0);
                if (!unit_cross(s, tolerance, normal)) {
                    bool found = false;
                    const PatchSample fallback =
                        normal_sample(set, p, static_cast<double>(i) / level,
                                      static_cast<double>(j) / level, tolerance, normal, found);
                    s.d_du = fallback.d_du;
                    s.d_dv = fallback.d_dv;
                    if (!found) {
                        normal = glm::dvec3(0.0, 0.0, 1.0);
                    }
                }
                const std::uint32_t vtx = first + j * row + i;
                out.positions[vtx] = glm::vec3(s.position);
                out.normals[vtx] = glm::vec3(normal);
                out.uvs[vtx] = glm::vec2(static_cast<float>(i) * inv, static_cast<float>(j) * inv);
                if (!out.tangents.empty()) {
                    // +u direction made orthogonal to the normal; at a collapsed edge dS/du can
                    // vanish, then the projection of dS/dv rotated into the plane stands in.
                    glm::dvec3 t = s.d_du - glm::dot(s.d_du, normal) * normal;
                    if (!(glm::length(t) > 1e-12 * extent)) {
                        t = glm::cross(s.d_dv, normal);
                    }
                    const double len = glm::length(t);
                    const glm::dvec3 unit = len > 0.0 ? t / len : glm::dvec3(1.0, 0.0, 0.0);
                    out.tangents[vtx] = glm::vec4(glm::vec3(unit), 1.0f);
                }
            }
        }
        idx = detail::grid_indices(idx, first, level, level);
    }
}

MeshData tessellate(const PatchSet& set, std::uint32_t level, Tangents tangents) {
    MeshData out;
    tessellate_into(out, set, level, tangents);
    return out;
}

} // namespace orrery::geometry
