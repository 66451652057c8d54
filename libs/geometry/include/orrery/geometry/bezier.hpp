#pragma once
// Bicubic Bezier patch sets (the course's `.patch` files, e.g. the Utah teapot) and their
// tessellation into a MeshData.
//
// The .patch format (text, LF or CRLF, final newline optional):
//   line 1:            the patch count N
//   lines 2..N+1:      16 comma-separated control point indices per patch, row-major 4 x 4
//   line N+2:          the control point count M
//   lines N+3..N+M+2:  one point per line, "x, y, z" (leading spaces allowed)
// Indices are 0-based and must be < M; N >= 1. Nothing but whitespace may follow the last point.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/primitives.hpp>
#include <orrery/geometry/result.hpp>

namespace orrery::geometry {

/// Control points shared by a set of bicubic patches. patches[k][4 r + c] is the index into
/// `points` of row r, column c of patch k.
struct PatchSet {
    std::vector<std::array<std::uint32_t, 16>> patches;
    std::vector<glm::vec3> points;
    friend bool operator==(const PatchSet&, const PatchSet&) = default;
};

/// The largest .patch file read_patches() accepts: 64 MiB (the course's teapot has 20 KiB).
inline constexpr std::uint64_t max_patch_file_bytes = std::uint64_t{64} << 20;

/// Parses .patch text; `file_name` only labels errors (`file:line: what is wrong`). A set without
/// patches is an error: it would tessellate to an empty model.
[[nodiscard]] Result<PatchSet> parse_patches(std::string_view text, const std::string& file_name);
/// Reads and parses a .patch file: a regular file of at most max_patch_file_bytes.
[[nodiscard]] Result<PatchSet> read_patches(const std::filesystem::path& path);

/// A point of a patch with its analytic first partial derivatives.
struct PatchSample {
    glm::dvec3 position;
    glm::dvec3 d_du;
    glm::dvec3 d_dv;
};

/// Evaluates patch `patch` of `set` at (u, v) in [0,1]^2 with the Bernstein basis:
/// S(u, v) = sum_r sum_c B_c(u) B_r(v) P[r][c] (u runs along a row, v down the rows; with this
/// choice cross(dS/du, dS/dv) points out of the Utah teapot).
/// Precondition: patch < set.patches.size() and every index < set.points.size().
[[nodiscard]] PatchSample evaluate_patch(const PatchSet& set, std::size_t patch, double u,
                                         double v);

/// The unit surface normal at (u, v): normalize(cross(dS/du, dS/dv)). Where that cross product
/// vanishes (the teapot's lid top and bottom collapse a whole patch edge to one point) it is the
/// limit taken at a parameter moved towards the patch centre by 1e-4, then 1e-3, 1e-2, 1e-1,
/// i.e. the normal the surface has as the degenerate edge is approached along the patch.
/// Always finite and unit; (0,0,1) only for a patch collapsed to a curve or a point.
[[nodiscard]] glm::dvec3 patch_normal(const PatchSet& set, std::size_t patch, double u, double v);

/// Counts for `patch_count` patches at tessellation `level` >= 1:
/// vertices (L+1)^2 per patch, indices 6 L^2 per patch (2 L^2 triangles).
[[nodiscard]] MeshSizes bezier_sizes(std::size_t patch_count, std::uint32_t level);

/// Tessellates every patch into an L x L grid (vertices are not shared between patches).
/// Vertex (i, j), i, j = 0..L, of patch k is at index k (L+1)^2 + j (L+1) + i and samples
/// u = i / L, v = j / L: position S(u, v), normal patch_normal(u, v), uv = (u, v), tangent (when
/// asked) dS/du made orthogonal to the normal, w = +1. Triangles are counter-clockwise seen from
/// the side cross(dS/du, dS/dv) faces: outside, for the Utah teapot.
/// Preconditions: level >= 1, every index < points.size(), the mesh fits 32-bit indices.
[[nodiscard]] MeshData tessellate(const PatchSet& set, std::uint32_t level,
                                  Tangents tangents = Tangents::No);
void tessellate_into(MeshData& out, const PatchSet& set, std::uint32_t level,
                     Tangents tangents = Tangents::No);

} // namespace orrery::geometry
