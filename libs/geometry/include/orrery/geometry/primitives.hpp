#pragma once
// Parametric primitives: plane, box, sphere, cone, cylinder, torus.
//
// Conventions shared by every primitive here:
//  - Right-handed, +Y up. Sizes are in model units, angles in radians.
//  - Triangles are counter-clockwise seen from outside (from the side the normals face).
//  - Normals are analytic (the surface normal at the vertex), never averaged from faces.
//  - Grid cells are split as the course's generator splits them (its reference screenshots), so
//    wireframes show the same lines. On the surfaces of revolution cell (i, j)..(i+1, j+1) (i along
//    u, j along v) is split along its (i+1, j)-(i, j+1) diagonal into (i,j) (i+1,j) (i,j+1) and
//    (i+1,j) (i+1,j+1) (i,j+1). On the plane and the box every diagonal runs along the sum of the
//    face's two in-plane axes: (0, 1, 1) on the X faces, (1, 0, 1) on the Y faces and the plane,
//    (1, 1, 0) on the Z faces.
//  - Texture coordinates are in [0,1], (0,0) = bottom-left of the image. Where a texture wraps
//    around a surface the seam vertices are duplicated (u = 0 and u = 1 both exist), so UVs never
//    wrap backwards inside a triangle.
//  - Angle theta around the Y axis is measured from +Z towards +X: a point on a circle of radius r
//  is
//    (r sin(theta), y, r cos(theta)), and u grows with theta (the texture's left edge is on +Z).
//  - Tangents (when requested) are unit, along +u, w = +1 handedness: bitangent = cross(n, t.xyz) *
//  w
//    points along +v.
//  - Broken preconditions (non-finite or non-positive sizes, too few slices/stacks/divisions, a
//    mesh whose vertex or index count would not fit in uint32) throw orrery::PreconditionError with
//    a message such as "geometry::sphere(): expected slices >= 3, got 2".
//  - Each `*_into` variant writes into `out`, reusing its capacity (benchmarks, repeated
//    tessellation); the plain variant returns a fresh value. Both produce identical meshes.

#include <cstdint>

#include <orrery/geometry/mesh.hpp>

namespace orrery::geometry {

/// Vertex and index counts of a mesh, computed without building it (64-bit, cannot overflow for
/// any accepted parameters).
struct MeshSizes {
    std::uint64_t vertices = 0;
    std::uint64_t indices = 0;
    friend bool operator==(const MeshSizes&, const MeshSizes&) = default;
};

/// Whether to also generate the optional per-vertex tangents.
enum class Tangents : bool { No = false, Yes = true };

/// Square in the XZ plane, centred at the origin, side `length`, facing +Y, split into
/// `divisions` x `divisions` cells. UV: u = (x + length/2) / length, v = (length/2 - z) / length
/// (the image is upright seen from above with -Z up the screen).
/// Vertices: (d+1)^2. Indices: 6 d^2 (2 d^2 triangles). d = divisions >= 1, length > 0.
[[nodiscard]] MeshData plane(float length, std::uint32_t divisions, Tangents = Tangents::No);
void plane_into(MeshData& out, float length, std::uint32_t divisions, Tangents = Tangents::No);
[[nodiscard]] MeshSizes plane_sizes(std::uint32_t divisions);

/// Axis-aligned cube centred at the origin, side `length`. Each of the 6 faces is its own
/// d x d grid (corner and edge vertices are duplicated per face) with the face normal and the whole
/// texture, upright: on the four side faces v runs along +Y; on the top face v runs along -Z, on
/// the bottom face along +Z (as if the side image were folded over the front edge, +Z face).
/// Vertices: 6 (d+1)^2. Indices: 36 d^2. d = divisions >= 1, length > 0.
[[nodiscard]] MeshData box(float length, std::uint32_t divisions, Tangents = Tangents::No);
void box_into(MeshData& out, float length, std::uint32_t divisions, Tangents = Tangents::No);
[[nodiscard]] MeshSizes box_sizes(std::uint32_t divisions);

/// Sphere centred at the origin. Latitude rings j = 0..stacks from the south pole (v = 0) to the
/// north pole (v = 1); theta = 2 pi i / slices, u = i / slices, i = 0..slices (seam duplicated).
/// Each pole is `slices` separate vertices, one per slice at the slice's mid u, normal (0, +-1, 0),
/// so every pole triangle has a well-defined UV and no triangle is degenerate.
/// normal = position / radius.
/// Vertices: 2 s + (t - 1)(s + 1). Indices: 6 s (t - 1) (2 s (t - 1) triangles).
/// s = slices >= 3, t = stacks >= 2, radius > 0.
[[nodiscard]] MeshData sphere(float radius, std::uint32_t slices, std::uint32_t stacks,
                              Tangents = Tangents::No);
void sphere_into(MeshData& out, float radius, std::uint32_t slices, std::uint32_t stacks,
                 Tangents = Tangents::No);
[[nodiscard]] MeshSizes sphere_sizes(std::uint32_t slices, std::uint32_t stacks);

/// Cone with its base disc (radius `radius`) on the XZ plane and its apex at (0, height, 0).
/// Side: rings j = 0..stacks-1 at y = height j / stacks with s + 1 vertices each (seam duplicated),
/// u = i / s, v = j / stacks; the apex is s vertices, one per slice at the slice's mid u, v = 1.
/// Side normals are the analytic slant normal normalize(height sin(theta), radius, height
/// cos(theta)) (the apex vertices use the slice's mid theta). Base: a fan of s triangles around
/// one centre vertex, normal -Y, planar UV u = 0.5 + x / (2 radius), v = 0.5 + z / (2 radius)
/// (upright seen from below with +Z up the screen).
/// Vertices: stacks (s + 1) + s + (s + 1). Indices: 6 s stacks (2 s stacks triangles).
/// s = slices >= 3, stacks >= 1, radius > 0, height > 0.
[[nodiscard]] MeshData cone(float radius, float height, std::uint32_t slices, std::uint32_t stacks,
                            Tangents = Tangents::No);
void cone_into(MeshData& out, float radius, float height, std::uint32_t slices,
               std::uint32_t stacks, Tangents = Tangents::No);
[[nodiscard]] MeshSizes cone_sizes(std::uint32_t slices, std::uint32_t stacks);

/// Cylinder of radius `radius` around the Y axis from y = 0 (base on the XZ plane) to y = height.
/// Side: rings j = 0..stacks of s + 1 vertices (seam duplicated), u = i / s, v = j / stacks,
/// radial normals (sin(theta), 0, cos(theta)). Caps: a fan of s triangles around a centre vertex
/// each, normals -Y (base) and +Y (top), planar UV as the cone's base (bottom: v along +Z, top: v
/// along -Z, both upright seen from outside).
/// Vertices: (stacks + 1)(s + 1) + 2 (s + 1). Indices: 6 s stacks + 6 s.
/// s = slices >= 3, stacks >= 1, radius > 0, height > 0.
[[nodiscard]] MeshData cylinder(float radius, float height, std::uint32_t slices,
                                std::uint32_t stacks, Tangents = Tangents::No);
void cylinder_into(MeshData& out, float radius, float height, std::uint32_t slices,
                   std::uint32_t stacks, Tangents = Tangents::No);
[[nodiscard]] MeshSizes cylinder_sizes(std::uint32_t slices, std::uint32_t stacks);

/// Torus around the Y axis: tube radius a = (outer - inner) / 2, tube centre circle of radius
/// R = inner + a in the XZ plane, so the torus spans radii [inner, outer]. `slices` rings around
/// the Y axis (theta, u = i / slices), `stacks` vertices around the tube (phi, v = j / stacks;
/// phi = 0 on the outer equator, increasing over the top). Both seams are duplicated.
/// position = ((R + a cos(phi)) sin(theta), a sin(phi), (R + a cos(phi)) cos(theta));
/// normal = (cos(phi) sin(theta), sin(phi), cos(phi) cos(theta)).
/// Vertices: (s + 1)(t + 1). Indices: 6 s t. s = slices >= 3, t = stacks >= 3,
/// 0 < inner < outer.
[[nodiscard]] MeshData torus(float inner_radius, float outer_radius, std::uint32_t slices,
                             std::uint32_t stacks, Tangents = Tangents::No);
void torus_into(MeshData& out, float inner_radius, float outer_radius, std::uint32_t slices,
                std::uint32_t stacks, Tangents = Tangents::No);
[[nodiscard]] MeshSizes torus_sizes(std::uint32_t slices, std::uint32_t stacks);

} // namespace orrery::geometry
