// sphere(), cone(), cylinder(), torus(): surfaces of revolution around the Y axis.
//
// Every generator computes sin/cos once per ring direction (CircleTable) and writes straight into
// the pre-sized arrays, so the inner loops are a handful of multiplies per vertex.
#include <orrery/geometry/primitives.hpp>

#include <cmath>
#include <numbers>

#include "detail.hpp"

namespace orrery::geometry {

namespace {

constexpr glm::vec4 tangent_along(float sin_t, float cos_t) {
    // d/dtheta of (sin, 0, cos): the +u direction on every surface of revolution here.
    return {cos_t, 0.0f, -sin_t, 1.0f};
}

// A fan of `s` triangles around a centre vertex at height y: the centre at `first`, the rim at
// first + 1 + i. Planar UV, upright seen from outside (up: v along -Z, down: v along +Z).
std::uint32_t* write_cap(MeshData& out, std::uint32_t first, float y, float radius, bool up,
                         const detail::CircleTable& ring, std::uint32_t s, std::uint32_t* idx) {
    const glm::vec3 normal(0.0f, up ? 1.0f : -1.0f, 0.0f);
    const float vs = up ? -0.5f : 0.5f;
    out.positions[first] = glm::vec3(0.0f, y, 0.0f);
    out.normals[first] = normal;
    out.uvs[first] = glm::vec2(0.5f, 0.5f);
    for (std::uint32_t i = 0; i < s; ++i) {
        const std::uint32_t v = first + 1 + i;
        out.positions[v] = glm::vec3(radius * ring.sin[i], y, radius * ring.cos[i]);
        out.normals[v] = normal;
        out.uvs[v] = glm::vec2(0.5f + 0.5f * ring.sin[i], 0.5f + vs * ring.cos[i]);
    }
    if (!out.tangents.empty()) {
        std::fill_n(out.tangents.begin() + first, std::size_t{s} + 1,
                    glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    }
    for (std::uint32_t i = 0; i < s; ++i) {
        const std::uint32_t a = first + 1 + i;
        const std::uint32_t b = first + 1 + (i + 1 == s ? 0 : i + 1);
        idx[0] = first;
        idx[1] = up ? a : b;
        idx[2] = up ? b : a;
        idx += 3;
    }
    return idx;
}

// One ring of s + 1 vertices (seam duplicated) at height y and ring radius rho, with normal
// (nr sin, ny, nr cos) and texture row v.
void write_ring(MeshData& out, std::uint32_t first, float y, float rho, float nr, float ny, float v,
                const detail::CircleTable& ring, std::uint32_t s) {
    glm::vec3* pos = out.positions.data() + first;
    glm::vec3* nrm = out.normals.data() + first;
    glm::vec2* uv = out.uvs.data() + first;
    const float inv = 1.0f / static_cast<float>(s);
    for (std::uint32_t i = 0; i <= s; ++i) {
        const float sn = ring.sin[i];
        const float cs = ring.cos[i];
        pos[i] = glm::vec3(rho * sn, y, rho * cs);
        nrm[i] = glm::vec3(nr * sn, ny, nr * cs);
        uv[i] = glm::vec2(static_cast<float>(i) * inv, v);
    }
    if (!out.tangents.empty()) {
        glm::vec4* tan = out.tangents.data() + first;
        for (std::uint32_t i = 0; i <= s; ++i) {
            tan[i] = tangent_along(ring.sin[i], ring.cos[i]);
        }
    }
}

// `s` single vertices at one point (a pole or an apex), one per slice at the slice's mid u.
void write_tip(MeshData& out, std::uint32_t first, glm::vec3 p, float nr, float ny, float v,
               const detail::CircleTable& mid, std::uint32_t s) {
    const float inv = 1.0f / static_cast<float>(s);
    for (std::uint32_t i = 0; i < s; ++i) {
        out.positions[first + i] = p;
        out.normals[first + i] = glm::vec3(nr * mid.sin[i], ny, nr * mid.cos[i]);
        out.uvs[first + i] = glm::vec2((static_cast<float>(i) + 0.5f) * inv, v);
        if (!out.tangents.empty()) {
            out.tangents[first + i] = tangent_along(mid.sin[i], mid.cos[i]);
        }
    }
}

} // namespace

MeshSizes sphere_sizes(std::uint32_t slices, std::uint32_t stacks) {
    const std::uint64_t s = slices;
    const std::uint64_t t = stacks;
    return {2 * s + (t - 1) * (s + 1), 6 * s * (t - 1)};
}

MeshSizes cone_sizes(std::uint32_t slices, std::uint32_t stacks) {
    const std::uint64_t s = slices;
    const std::uint64_t t = stacks;
    return {t * (s + 1) + s + (s + 1), 6 * s * t};
}

MeshSizes cylinder_sizes(std::uint32_t slices, std::uint32_t stacks) {
    const std::uint64_t s = slices;
    const std::uint64_t t = stacks;
    return {(t + 1) * (s + 1) + 2 * (s + 1), 6 * s * t + 6 * s};
}

MeshSizes torus_sizes(std::uint32_t slices, std::uint32_t stacks) {
    const std::uint64_t s = slices;
    const std::uint64_t t = stacks;
    return {(s + 1) * (t + 1), 6 * s * t};
}

void sphere_into(MeshData& out, float radius, std::uint32_t slices, std::uint32_t stacks,
                 Tangents tangents) {
    detail::require_positive("sphere", "radius", radius);
    detail::require_at_least("sphere", "slices", slices, 3);
    detail::require_at_least("sphere", "stacks", stacks, 2);
    const MeshSizes sizes = sphere_sizes(slices, stacks);
    detail::require_representable("sphere", sizes);
    detail::resize(out, sizes, tangents);
    const std::uint32_t s = slices;
    detail::CircleTable ring;
    detail::CircleTable mid;
    ring.build(s);
    mid.build(s, 0.5);

    write_tip(out, 0, glm::vec3(0.0f, -radius, 0.0f), 0.0f, -1.0f, 0.0f, mid, s);
    for (std::uint32_t j = 1; j < stacks; ++j) {
        const double phi = std::numbers::pi * (static_cast<double>(j) / stacks - 0.5);
        const auto sp = static_cast<float>(std::sin(phi));
        const auto cp = static_cast<float>(std::cos(phi));
        write_ring(out, s + (j - 1) * (s + 1), radius * sp, radius * cp, cp, sp,
                   static_cast<float>(j) / static_cast<float>(stacks), ring, s);
    }
    const std::uint32_t north = s + (stacks - 1) * (s + 1);
    write_tip(out, north, glm::vec3(0.0f, radius, 0.0f), 0.0f, 1.0f, 1.0f, mid, s);

    std::uint32_t* idx = out.indices.data();
    const std::uint32_t first_ring = s;
    const std::uint32_t last_ring = north - (s + 1);
    for (std::uint32_t i = 0; i < s; ++i) { // south cap: the grid's bottom row collapsed
        idx[0] = i;
        idx[1] = first_ring + i + 1;
        idx[2] = first_ring + i;
        idx += 3;
    }
    idx = detail::grid_indices(idx, first_ring, s, stacks - 2, detail::Diagonal::Falling);
    for (std::uint32_t i = 0; i < s; ++i) { // north cap: the grid's top row collapsed
        idx[0] = last_ring + i;
        idx[1] = last_ring + i + 1;
        idx[2] = north + i;
        idx += 3;
    }
}

void cone_into(MeshData& out, float radius, float height, std::uint32_t slices,
               std::uint32_t stacks, Tangents tangents) {
    detail::require_positive("cone", "radius", radius);
    detail::require_positive("cone", "height", height);
    detail::require_at_least("cone", "slices", slices, 3);
    detail::require_at_least("cone", "stacks", stacks, 1);
    const MeshSizes sizes = cone_sizes(slices, stacks);
    detail::require_representable("cone", sizes);
    detail::resize(out, sizes, tangents);
    const std::uint32_t s = slices;
    detail::CircleTable ring;
    detail::CircleTable mid;
    ring.build(s);
    mid.build(s, 0.5);

    // Slant normal: the side is (r (1 - t) sin, h t, r (1 - t) cos); its outward normal is
    // (h sin, r, h cos) / sqrt(h^2 + r^2), the same on every ring.
    const double len = std::hypot(static_cast<double>(radius), static_cast<double>(height));
    const auto nr = static_cast<float>(height / len);
    const auto ny = static_cast<float>(radius / len);
    for (std::uint32_t j = 0; j < stacks; ++j) {
        const double t = static_cast<double>(j) / stacks;
        write_ring(out, j * (s + 1), static_cast<float>(height * t),
                   static_cast<float>(radius * (1.0 - t)), nr, ny, static_cast<float>(t), ring, s);
    }
    const std::uint32_t apex = stacks * (s + 1);
    write_tip(out, apex, glm::vec3(0.0f, height, 0.0f), nr, ny, 1.0f, mid, s);

    std::uint32_t* idx =
        detail::grid_indices(out.indices.data(), 0, s, stacks - 1, detail::Diagonal::Falling);
    const std::uint32_t top_ring = apex - (s + 1);
    for (std::uint32_t i = 0; i < s; ++i) {
        idx[0] = top_ring + i;
        idx[1] = top_ring + i + 1;
        idx[2] = apex + i;
        idx += 3;
    }
    write_cap(out, apex + s, 0.0f, radius, false, ring, s, idx);
}

void cylinder_into(MeshData& out, float radius, float height, std::uint32_t slices,
                   std::uint32_t stacks, Tangents tangents) {
    detail::require_positive("cylinder", "radius", radius);
    detail::require_positive("cylinder", "height", height);
    detail::require_at_least("cylinder", "slices", slices, 3);
    detail::require_at_least("cylinder", "stacks", stacks, 1);
    const MeshSizes sizes = cylinder_sizes(slices, stacks);
    detail::require_representable("cylinder", sizes);
    detail::resize(out, sizes, tangents);
    const std::uint32_t s = slices;
    detail::CircleTable ring;
    ring.build(s);
    for (std::uint32_t j = 0; j <= stacks; ++j) {
        const double t = static_cast<double>(j) / stacks;
        // The top ring is exactly `height`, so it coincides with the top cap's rim.
        const float y = j == stacks ? height : static_cast<float>(height * t);
        write_ring(out, j * (s + 1), y, radius, 1.0f, 0.0f, static_cast<float>(t), ring, s);
    }
    std::uint32_t* idx =
        detail::grid_indices(out.indices.data(), 0, s, stacks, detail::Diagonal::Falling);
    const std::uint32_t caps = (stacks + 1) * (s + 1);
    idx = write_cap(out, caps, 0.0f, radius, false, ring, s, idx);
    write_cap(out, caps + s + 1, height, radius, true, ring, s, idx);
}

void torus_into(MeshData& out, float inner_radius, float outer_radius, std::uint32_t slices,
                std::uint32_t stacks, Tangents tangents) {
    detail::require_positive("torus", "inner_radius", inner_radius);
    detail::require_positive("torus", "outer_radius", outer_radius);
    if (!(outer_radius > inner_radius)) {
        detail::fail("torus", "expected outer_radius > inner_radius, got " +
                                  detail::show(outer_radius) + " <= " + detail::show(inner_radius));
    }
    detail::require_at_least("torus", "slices", slices, 3);
    detail::require_at_least("torus", "stacks", stacks, 3);
    const MeshSizes sizes = torus_sizes(slices, stacks);
    detail::require_representable("torus", sizes);
    detail::resize(out, sizes, tangents);
    const std::uint32_t s = slices;
    detail::CircleTable around; // theta, around the Y axis
    detail::CircleTable tube;   // phi, around the tube
    around.build(s);
    tube.build(stacks);
    const float a = 0.5f * (outer_radius - inner_radius);
    const float centre = inner_radius + a;
    for (std::uint32_t j = 0; j <= stacks; ++j) {
        const float cp = tube.cos[j];
        const float sp = tube.sin[j];
        write_ring(out, j * (s + 1), a * sp, centre + a * cp, cp, sp,
                   static_cast<float>(j) / static_cast<float>(stacks), around, s);
    }
    detail::grid_indices(out.indices.data(), 0, s, stacks, detail::Diagonal::Falling);
}

MeshData sphere(float radius, std::uint32_t slices, std::uint32_t stacks, Tangents tangents) {
    MeshData out;
    sphere_into(out, radius, slices, stacks, tangents);
    return out;
}

MeshData cone(float radius, float height, std::uint32_t slices, std::uint32_t stacks,
              Tangents tangents) {
    MeshData out;
    cone_into(out, radius, height, slices, stacks, tangents);
    return out;
}

MeshData cylinder(float radius, float height, std::uint32_t slices, std::uint32_t stacks,
                  Tangents tangents) {
    MeshData out;
    cylinder_into(out, radius, height, slices, stacks, tangents);
    return out;
}

MeshData torus(float inner_radius, float outer_radius, std::uint32_t slices, std::uint32_t stacks,
               Tangents tangents) {
    MeshData out;
    torus_into(out, inner_radius, outer_radius, slices, stacks, tangents);
    return out;
}

} // namespace orrery::geometry
