#pragma once
// Private helpers shared by the generators: precondition checks, buffer sizing, grid indices.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/primitives.hpp>

namespace orrery::geometry::detail {

/// The shortest text that reads back as `value` ("2", "0.1", "nan"), for messages.
std::string show(float value);

[[noreturn]] void fail(const char* function, const std::string& what);

/// `value` must be finite and > 0.
void require_positive(const char* function, const char* name, float value);
/// `value` must be >= `minimum`.
void require_at_least(const char* function, const char* name, std::uint32_t value,
                      std::uint32_t minimum);
/// Both counts must fit in uint32 (indices are 32-bit, and so are GL draw counts).
void require_representable(const char* function, MeshSizes sizes);

/// Resizes every array of `out` to `sizes` (tangents to 0 unless wanted). Reuses capacity, so a
/// mesh regenerated into the same MeshData touches no new pages.
void resize(MeshData& out, MeshSizes sizes, Tangents tangents);

/// Why `mesh` cannot be written as glTF (invalid, no triangles, a non-finite value, too large for
/// a GLB), or nullopt when it can.
std::optional<std::string> gltf_problem(const MeshData& mesh);

/// Which diagonal splits each grid cell (i, j)..(i+1, j+1).
enum class Diagonal {
    /// (i,j)-(i+1,j+1): triangles (i,j) (i+1,j) (i+1,j+1) and (i,j) (i+1,j+1) (i,j+1).
    Rising,
    /// (i+1,j)-(i,j+1), the course's split: triangles (i,j) (i+1,j) (i,j+1) and
    /// (i+1,j) (i+1,j+1) (i,j+1).
    Falling,
};

/// Indices of a (nu x nv)-cell grid whose vertex (i, j) is base + j (nu + 1) + i, i along u, j
/// along v, each cell split along `diagonal`. Every triangle is counter-clockwise seen from the
/// side cross(dP/du, dP/dv) points to. Returns one past the last index written.
std::uint32_t* grid_indices(std::uint32_t* out, std::uint32_t base, std::uint32_t nu,
                            std::uint32_t nv, Diagonal diagonal = Diagonal::Rising);

/// sin and cos of 2 pi k / n for k = 0..n, with the k = n entry an exact copy of k = 0 so seam
/// vertices coincide bit for bit. Computed in double, stored as float.
struct CircleTable {
    std::vector<float> sin;
    std::vector<float> cos;
    void build(std::uint32_t n, double offset = 0.0);
};

/// -half + length k / n for k = 0..n, symmetric: entry n - k is exactly -entry k, so mirrored
/// faces of a box share their edge positions bit for bit.
void symmetric_steps(std::vector<float>& out, float length, std::uint32_t n);

} // namespace orrery::geometry::detail
