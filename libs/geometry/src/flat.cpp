// plane() and box(): axis-aligned grids.
#include <orrery/geometry/primitives.hpp>

#include "detail.hpp"

namespace orrery::geometry {

namespace {

// One axis-aligned face: the position component each grid axis drives, and its sign.
struct Face {
    int u_axis;
    float u_sign;
    int v_axis;
    float v_sign;
    int n_axis;
    float n_sign;
    detail::Diagonal diagonal;
};

// u x v = n for every face, so the generic grid winding is counter-clockwise from outside. The
// split of each cell follows the course's box (its reference screenshots): every diagonal runs
// along the sum of the face's two in-plane axes, (0, 1, 1) on the X faces, (1, 0, 1) on the Y
// faces, (1, 1, 0) on the Z faces, whichever way the face's u and v point.
constexpr detail::Diagonal R = detail::Diagonal::Rising;
constexpr detail::Diagonal F = detail::Diagonal::Falling;
constexpr Face box_faces[6] = {
    {2, -1.0f, 1, 1.0f, 0, 1.0f, F},  // +X: u = -Z, v = +Y
    {2, 1.0f, 1, 1.0f, 0, -1.0f, R},  // -X: u = +Z, v = +Y
    {0, 1.0f, 2, -1.0f, 1, 1.0f, F},  // +Y: u = +X, v = -Z
    {0, 1.0f, 2, 1.0f, 1, -1.0f, R},  // -Y: u = +X, v = +Z
    {0, 1.0f, 1, 1.0f, 2, 1.0f, R},   // +Z: u = +X, v = +Y
    {0, -1.0f, 1, 1.0f, 2, -1.0f, F}, // -Z: u = -X, v = +Y
};

// Writes the (d+1)^2 vertices of one face starting at `first`. `steps` is symmetric, so
// sign * steps[k] is steps[k] or exactly steps[d - k]: shared edges coincide bit for bit.
void write_face(MeshData& out, std::size_t first, const Face& f, float offset,
                const std::vector<float>& steps, std::uint32_t d) {
    glm::vec3* pos = out.positions.data() + first;
    glm::vec3* nrm = out.normals.data() + first;
    glm::vec2* uv = out.uvs.data() + first;
    glm::vec3 normal(0.0f);
    normal[f.n_axis] = f.n_sign;
    // Axis vectors with one +-1 component: each position component gets exactly one non-zero
    // term, so sign * steps[k] stays exact (and equal to steps[d - k]) while the loop is plain
    // multiply-adds the compiler can vectorise.
    glm::vec3 u_dir(0.0f);
    glm::vec3 v_dir(0.0f);
    u_dir[f.u_axis] = f.u_sign;
    v_dir[f.v_axis] = f.v_sign;
    glm::vec3 centre(0.0f);
    centre[f.n_axis] = offset;
    const float inv = 1.0f / static_cast<float>(d);
    for (std::uint32_t j = 0; j <= d; ++j) {
        const glm::vec3 row = centre + v_dir * steps[j];
        const float tv = static_cast<float>(j) * inv;
        for (std::uint32_t i = 0; i <= d; ++i) {
            pos[i] = row + u_dir * steps[i];
            nrm[i] = normal;
            uv[i] = glm::vec2(static_cast<float>(i) * inv, tv);
        }
        pos += d + 1;
        nrm += d + 1;
        uv += d + 1;
    }
    if (!out.tangents.empty()) {
        glm::vec4 t(0.0f, 0.0f, 0.0f, 1.0f);
        t[f.u_axis] = f.u_sign;
        std::fill_n(out.tangents.begin() + static_cast<std::ptrdiff_t>(first),
                    (std::size_t{d} + 1) * (std::size_t{d} + 1), t);
    }
}

} // namespace

MeshSizes plane_sizes(std::uint32_t divisions) {
    const std::uint64_t d = divisions;
    return {(d + 1) * (d + 1), 6 * d * d};
}

MeshSizes box_sizes(std::uint32_t divisions) {
    const std::uint64_t d = divisions;
    return {6 * (d + 1) * (d + 1), 36 * d * d};
}

void plane_into(MeshData& out, float length, std::uint32_t divisions, Tangents tangents) {
    detail::require_positive("plane", "length", length);
    detail::require_at_least("plane", "divisions", divisions, 1);
    const MeshSizes sizes = plane_sizes(divisions);
    detail::require_representable("plane", sizes);
    detail::resize(out, sizes, tangents);
    std::vector<float> steps;
    detail::symmetric_steps(steps, length, divisions);
    // The +Y face of a box, moved to y = 0.
    write_face(out, 0, box_faces[2], 0.0f, steps, divisions);
    detail::grid_indices(out.indices.data(), 0, divisions, divisions, box_faces[2].diagonal);
}

void box_into(MeshData& out, float length, std::uint32_t divisions, Tangents tangents) {
    detail::require_positive("box", "length", length);
    detail::require_at_least("box", "divisions", divisions, 1);
    const MeshSizes sizes = box_sizes(divisions);
    detail::require_representable("box", sizes);
    detail::resize(out, sizes, tangents);
    std::vector<float> steps;
    detail::symmetric_steps(steps, length, divisions);
    const std::uint32_t per_face = (divisions + 1) * (divisions + 1);
    std::uint32_t* idx = out.indices.data();
    for (std::uint32_t f = 0; f < 6; ++f) {
        const Face& face = box_faces[f];
        // steps[d] is exactly +length/2 and steps[0] exactly -length/2.
        const float offset = face.n_sign > 0 ? steps[divisions] : steps[0];
        write_face(out, std::size_t{f} * per_face, face, offset, steps, divisions);
        idx = detail::grid_indices(idx, f * per_face, divisions, divisions, face.diagonal);
    }
}

MeshData plane(float length, std::uint32_t divisions, Tangents tangents) {
    MeshData out;
    plane_into(out, length, divisions, tangents);
    return out;
}

MeshData box(float length, std::uint32_t divisions, Tangents tangents) {
    MeshData out;
    box_into(out, length, divisions, tangents);
    return out;
}

} // namespace orrery::geometry
