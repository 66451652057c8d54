#pragma once
// Level of detail: a chain of simplified versions of a mesh (meshoptimizer's simplifier, from
// Debian's libmeshoptimizer-dev), and the choice of a level from the size of the mesh on screen,
// with hysteresis so that a draw near a threshold does not flicker between two levels.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include <orrery/geometry/mesh.hpp>

namespace orrery::render {

/// One simplified version of a mesh.
struct LodLevel {
    /// The kept vertices of the full mesh (positions, normals, uvs, tangents as they were, unused
    /// ones left out) and fewer triangles over them, counter-clockwise as before.
    geometry::MeshData mesh;
    /// How far the simplified surface may lie from the full one, in model units (meshoptimizer's
    /// error estimate times the mesh's extent).
    float error = 0.0f;
};

struct LodChainOptions {
    int max_levels = 3; ///< at most this many levels after the full mesh, >= 0
    float ratio = 0.5f; ///< each level aims at this fraction of the one before, in (0, 1)
    std::size_t min_triangles = 4; ///< no level below this many triangles, >= 1
};

/// The coarser levels of `mesh` (the full mesh itself is level 0 and is not in the result): each
/// aims at `ratio` times the triangles of the one before, simplified from the full mesh (so each
/// error is measured against it); where the topology-keeping simplifier cannot get below 3/4 of
/// the previous level (UV seams and borders are kept), the topology-ignoring one is used, but
/// only for a smooth mesh (every two vertices at one position share their normal: seams of
/// texture coordinates only, whose texture it may smear on the tiny objects such levels are
/// drawn for; a hard edge, as a box's, would take a neighbour face's normal). The
/// chain stops early when a level would not be at most 3/4 of the one before or below
/// `min_triangles`. Errors do not decrease along the chain. Precondition: indices form
/// triangles (a multiple of 3) within the positions; options in range.
[[nodiscard]] std::vector<LodLevel> lod_chain(const geometry::MeshData& mesh,
                                              const LodChainOptions& options = {});

/// The level to draw. `errors[k - 1]` is level k's error in model units (non-decreasing; level
/// 0, the full mesh, has none); `pixels_per_unit` the size on screen of one model unit at the
/// draw (its world scale times the projection's pixels per world unit at its distance). Level k
/// may be entered when errors[k - 1] * pixels_per_unit <= max_error_pixels * (1 - hysteresis),
/// and kept while errors[k - 1] * pixels_per_unit <= max_error_pixels: the result is the
/// coarsest level that may be entered, or `previous` (the level of the frame before; 0 for
/// none) when that is coarser and may still be kept, else the coarsest that may be kept below
/// it. Precondition: max_error_pixels > 0, hysteresis in [0, 1).
[[nodiscard]] int select_lod(std::span<const float> errors, float pixels_per_unit,
                             float max_error_pixels, int previous, float hysteresis) noexcept;

/// The sphere of a closed mesh's volume, centred on its centroid: what a sphere impostor
/// (ViewOptions::impostor_pixels) draws in its place when it covers a few pixels, so that the blob
/// on screen has the mesh's area on average over its orientations (exactly for a sphere).
struct VolumeSphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f; ///< (3 V / 4 pi)^(1/3), model units
};

/// The volume sphere of `mesh` (the divergence theorem over its counter-clockwise triangles), or
/// none when the mesh encloses less than 1/20 of its bounding sphere's volume: an open or flat
/// mesh (a plane, a ring of one side), an inside-out one, or a thin one, which a sphere would
/// misrepresent. Precondition: as lod_chain().
[[nodiscard]] std::optional<VolumeSphere> volume_sphere(const geometry::MeshData& mesh);

} // namespace orrery::render
