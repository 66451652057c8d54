#pragma once
// Property checks shared by the geometry tests. Each returns a description of the first
// violation (empty when the property holds), so a failing CHECK says what and where.

#include <functional>
#include <string>

#include <orrery/geometry/mesh.hpp>

namespace orrery::test {

/// validate() passes; every position, normal, uv (and tangent) is finite; normals (and tangent
/// xyz) are unit within 1e-5; tangent w is +-1 and orthogonal to the normal; uvs lie in [0,1].
std::string check_attributes(const geometry::MeshData& mesh);

/// No triangle has zero area, and the normal at each corner of every triangle lies on the side
/// its counter-clockwise winding faces: dot(face normal, vertex normal) > min_dot.
std::string check_winding(const geometry::MeshData& mesh, float min_dot = 0.0f);

/// For every triangle with a non-degenerate UV map: each corner's tangent xyz points along the
/// triangle's +u direction in space and cross(normal, tangent) * w along its +v direction.
std::string check_tangent_frame(const geometry::MeshData& mesh);

/// `distance(position)` (the distance of a point from the analytic surface) stays below `tol`.
std::string check_on_surface(const geometry::MeshData& mesh,
                             const std::function<double(const glm::dvec3&)>& distance, double tol);

/// Once bit-identical positions are merged, every edge is shared by exactly two triangles that
/// use it in opposite directions (closed, consistently oriented 2-manifold). `euler` receives
/// V - E + F of the merged mesh.
std::string check_closed(const geometry::MeshData& mesh, long& euler);

/// Total triangle area and enclosed signed volume (divergence theorem), in double.
double surface_area(const geometry::MeshData& mesh);
double signed_volume(const geometry::MeshData& mesh);

} // namespace orrery::test
