// The geometry-only consumer: a sphere from the installed orrery::geometry, its counts checked
// against the documented formulas (sphere_sizes) and its vertices against the surface.
#include <orrery/geometry/primitives.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

int main() {
    namespace geometry = orrery::geometry;
    const geometry::MeshData mesh = geometry::sphere(2.0f, 12, 6);
    const geometry::MeshSizes sizes = geometry::sphere_sizes(12, 6);
    if (mesh.vertex_count() != sizes.vertices || mesh.indices.size() != sizes.indices ||
        mesh.indices.empty()) {
        std::fprintf(stderr,
                     "consumer: sphere(2, 12, 6) has %zu vertices and %zu indices, "
                     "sphere_sizes says %llu and %llu\n",
                     mesh.vertex_count(), mesh.indices.size(),
                     static_cast<unsigned long long>(sizes.vertices),
                     static_cast<unsigned long long>(sizes.indices));
        return 1;
    }
    for (const glm::vec3& p : mesh.positions) {
        if (std::abs(glm::length(p) - 2.0f) > 1e-5f) {
            std::fprintf(stderr, "consumer: a vertex is off the sphere of radius 2\n");
            return 1;
        }
    }
    std::printf("geometry: sphere(2, 12, 6): %zu vertices, %zu triangles\n", mesh.vertex_count(),
                mesh.triangle_count());
    return 0;
}
