#pragma once
// GPU meshes. upload_mesh() is the one CPU -> GPU bridge for geometry: a geometry::MeshData goes
// into an immutable interleaved vertex buffer and a 32-bit index buffer behind one vertex array.

#include <cstdint>
#include <string_view>

#include <orrery/geometry/mesh.hpp>
#include <orrery/render/gl_object.hpp>

namespace orrery::render {

/// Vertex attribute locations every mesh shader uses.
inline constexpr unsigned attribute_position = 0; ///< vec3
inline constexpr unsigned attribute_normal = 1;   ///< vec3
inline constexpr unsigned attribute_uv = 2;       ///< vec2

/// Interleaved vertex layout in the vertex buffer: position, normal, uv (32 bytes, no padding).
/// Tangents of the MeshData are not uploaded (no shader uses them yet).
struct GpuVertex {
    float position[3];
    float normal[3];
    float uv[2];
};
static_assert(sizeof(GpuVertex) == 32);

/// A mesh on the GPU. Move-only; draw with glDrawElements*(GL_TRIANGLES, index_count,
/// GL_UNSIGNED_INT) after binding vertex_array().
class GpuMesh {
public:
    GpuMesh() = default;
    [[nodiscard]] unsigned vertex_array() const noexcept { return vao_.id(); }
    [[nodiscard]] std::uint32_t index_count() const noexcept { return index_count_; }
    [[nodiscard]] std::uint32_t vertex_count() const noexcept { return vertex_count_; }

private:
    friend GpuMesh upload_mesh(const geometry::MeshData& mesh, std::string_view label);
    GlVertexArray vao_;
    GlBuffer vertices_;
    GlBuffer indices_;
    std::uint32_t index_count_ = 0;
    std::uint32_t vertex_count_ = 0;
};

/// Uploads `mesh` once (immutable storage, glNamedBufferStorage). Precondition: the mesh is valid
/// (geometry::validate) and has fewer than 2^32 vertices; a broken mesh throws PreconditionError
/// naming the broken invariant.
[[nodiscard]] GpuMesh upload_mesh(const geometry::MeshData& mesh, std::string_view label = "mesh");

} // namespace orrery::render
