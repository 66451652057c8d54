#pragma once
// Private: triangulation of the polygons model files hold (OBJ faces of any size).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace orrery::geometry::detail {

/// How triangulate_polygon went.
enum class Triangulation {
    Exact,    ///< a triangulation of the polygon's area (ears, or a fan of a convex polygon)
    Fallback, ///< degenerate, self-intersecting or too costly: partly or wholly a fan
};

/// Triangulates the polygon with corners `points[0..n)` (n >= 3), in order, counter-clockwise seen
/// from the side it faces. Appends n - 2 triangles as index triples into `points` to `out`, each
/// with the polygon's orientation. Convex polygons become the fan (0, k, k+1); concave ones are
/// ear-clipped in the plane of their Newell normal, so no triangle covers area outside the polygon.
Triangulation triangulate_polygon(const glm::vec3* points, std::size_t n,
                                  std::vector<std::uint32_t>& out);

} // namespace orrery::geometry::detail
