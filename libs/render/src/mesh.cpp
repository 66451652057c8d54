#include <orrery/render/mesh.hpp>

#include <glad/gl.h>

#include <fmt/format.h>

#include <cstddef>
#include <string>
#include <vector>

namespace orrery::render {

GpuMesh upload_mesh(const geometry::MeshData& mesh, std::string_view label) {
    if (const Status valid = geometry::validate(mesh); !valid) {
        throw PreconditionError(fmt::format("render::upload_mesh(): invalid mesh '{}': {}", label,
                                            valid.error().describe()));
    }
    if (mesh.vertex_count() >= 0xFFFFFFFFu) {
        throw PreconditionError(
            fmt::format("render::upload_mesh(): too many vertices ({})", mesh.vertex_count()));
    }
    std::vector<GpuVertex> vertices(mesh.vertex_count());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        const glm::vec3& n = mesh.normals[i];
        const glm::vec2& t = mesh.uvs[i];
        vertices[i] = GpuVertex{{p.x, p.y, p.z}, {n.x, n.y, n.z}, {t.x, t.y}};
    }
    GpuMesh gpu;
    const std::string name(label);
    gpu.vao_ = GlVertexArray::create(name);
    gpu.vertices_ = GlBuffer::create(name + " vertices");
    gpu.indices_ = GlBuffer::create(name + " indices");
    // Zero-sized storage is not allowed; an empty mesh still gets a 1-element buffer.
    glNamedBufferStorage(
        gpu.vertices_.id(),
        static_cast<GLsizeiptr>(std::max<std::size_t>(vertices.size(), 1) * sizeof(GpuVertex)),
        vertices.empty() ? nullptr : vertices.data(), 0);
    glNamedBufferStorage(gpu.indices_.id(),
                         static_cast<GLsizeiptr>(std::max<std::size_t>(mesh.indices.size(), 1) *
                                                 sizeof(std::uint32_t)),
                         mesh.indices.empty() ? nullptr : mesh.indices.data(), 0);

    const GLuint vao = gpu.vao_.id();
    glVertexArrayVertexBuffer(vao, 0, gpu.vertices_.id(), 0, sizeof(GpuVertex));
    glVertexArrayElementBuffer(vao, gpu.indices_.id());
    glEnableVertexArrayAttrib(vao, attribute_position);
    glEnableVertexArrayAttrib(vao, attribute_normal);
    glEnableVertexArrayAttrib(vao, attribute_uv);
    glVertexArrayAttribFormat(vao, attribute_position, 3, GL_FLOAT, GL_FALSE,
                              offsetof(GpuVertex, position));
    glVertexArrayAttribFormat(vao, attribute_normal, 3, GL_FLOAT, GL_FALSE,
                              offsetof(GpuVertex, normal));
    glVertexArrayAttribFormat(vao, attribute_uv, 2, GL_FLOAT, GL_FALSE, offsetof(GpuVertex, uv));
    glVertexArrayAttribBinding(vao, attribute_position, 0);
    glVertexArrayAttribBinding(vao, attribute_normal, 0);
    glVertexArrayAttribBinding(vao, attribute_uv, 0);
    gpu.index_count_ = static_cast<std::uint32_t>(mesh.indices.size());
    gpu.vertex_count_ = static_cast<std::uint32_t>(mesh.vertex_count());
    return gpu;
}

} // namespace orrery::render
