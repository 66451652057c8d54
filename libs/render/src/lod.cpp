#include <orrery/render/lod.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string_view>
#include <tuple>

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <meshoptimizer.h>

#include <orrery/geometry/result.hpp>

namespace orrery::render {

namespace {

// The vertices `indices` use, renumbered in order of first use.
geometry::MeshData compact(const geometry::MeshData& mesh, std::span<const std::uint32_t> indices) {
    constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> remap(mesh.vertex_count(), unused);
    geometry::MeshData out;
    out.indices.reserve(indices.size());
    for (const std::uint32_t i : indices) {
        if (remap[i] == unused) {
            remap[i] = static_cast<std::uint32_t>(out.positions.size());
            out.positions.push_back(mesh.positions[i]);
            if (!mesh.normals.empty()) {
                out.normals.push_back(mesh.normals[i]);
            }
            if (!mesh.uvs.empty()) {
                out.uvs.push_back(mesh.uvs[i]);
            }
            if (!mesh.tangents.empty()) {
                out.tangents.push_back(mesh.tangents[i]);
            }
        }
        out.indices.push_back(remap[i]);
    }
    return out;
}

// Whether every two vertices at one position have the same normal (within 1 degree or so): the
// mesh has seams of texture coordinates only, no hard edges. The topology-ignoring simplifier
// merges such vertices into one and keeps one of them: harmless for a smooth surface at the small
// sizes its levels are drawn at, wrong for a box (a face would take its neighbour's normal).
bool smooth(const geometry::MeshData& mesh) {
    if (mesh.normals.empty()) {
        return true;
    }
    std::vector<std::uint32_t> order(mesh.vertex_count());
    for (std::uint32_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    const auto key = [&](std::uint32_t i) {
        const glm::vec3& p = mesh.positions[i];
        return std::tuple(p.x, p.y, p.z);
    };
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    for (std::size_t k = 1; k < order.size(); ++k) {
        if (key(order[k]) == key(order[k - 1]) &&
            glm::dot(mesh.normals[order[k]], mesh.normals[order[k - 1]]) < 0.9998f) {
            return false;
        }
    }
    return true;
}

// The precondition of lod_chain() and volume_sphere(): indices form triangles within the
// positions.
void require_triangles(const geometry::MeshData& mesh, std::string_view function) {
    if (mesh.indices.size() % 3 != 0) {
        throw PreconditionError(fmt::format("{}: expected a multiple of 3 indices, got {}",
                                            function, mesh.indices.size()));
    }
    for (const std::uint32_t i : mesh.indices) {
        if (i >= mesh.vertex_count()) {
            throw PreconditionError(
                fmt::format("{}: expected indices below the {} vertices, got {}", function,
                            mesh.vertex_count(), i));
        }
    }
}

} // namespace

std::vector<LodLevel> lod_chain(const geometry::MeshData& mesh, const LodChainOptions& options) {
    if (options.max_levels < 0 || !(options.ratio > 0.0f && options.ratio < 1.0f) ||
        options.min_triangles < 1) {
        throw PreconditionError(fmt::format("render::lod_chain(): expected max_levels >= 0, ratio "
                                            "in (0, 1) and min_triangles >= 1, got {}, {} and {}",
                                            options.max_levels, options.ratio,
                                            options.min_triangles));
    }
    require_triangles(mesh, "render::lod_chain()");
    std::vector<LodLevel> chain;
    if (mesh.indices.empty()) {
        return chain;
    }
    const float* positions = &mesh.positions[0].x;
    const std::size_t stride = sizeof(glm::vec3);
    const float scale = meshopt_simplifyScale(positions, mesh.vertex_count(), stride);
    const bool sloppy_allowed = smooth(mesh);
    std::vector<std::uint32_t> simplified(mesh.indices.size());
    std::size_t previous = mesh.indices.size();
    float previous_error = 0.0f;
    for (int level = 1; level <= options.max_levels; ++level) {
        const std::size_t target = std::max<std::size_t>(
            3 * options.min_triangles,
            static_cast<std::size_t>(static_cast<float>(previous / 3) * options.ratio) * 3);
        if (target * 4 > previous * 3) {
            break;
        }
        float error = 0.0f;
        std::size_t count =
            meshopt_simplify(simplified.data(), mesh.indices.data(), mesh.indices.size(), positions,
                             mesh.vertex_count(), stride, target, FLT_MAX, 0, &error);
        if (count * 4 > previous * 3 && sloppy_allowed) {
            count = meshopt_simplifySloppy(simplified.data(), mesh.indices.data(),
                                           mesh.indices.size(), positions, mesh.vertex_count(),
                                           stride, target, FLT_MAX, &error);
        }
        if (count < 3 * options.min_triangles || count * 4 > previous * 3) {
            break;
        }
        const float model_error = std::max(previous_error, error * scale);
        chain.push_back({compact(mesh, std::span(simplified.data(), count)), model_error});
        previous = count;
        previous_error = model_error;
    }
    return chain;
}

std::optional<VolumeSphere> volume_sphere(const geometry::MeshData& mesh) {
    require_triangles(mesh, "render::volume_sphere()");
    if (mesh.positions.empty()) {
        return std::nullopt;
    }
    // Relative to a point inside the bounds, for precision: each triangle with it spans a
    // tetrahedron of signed volume a . (b x c) / 6, centroid (o + a + b + c) / 4.
    glm::dvec3 lo(mesh.positions[0]);
    glm::dvec3 hi = lo;
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 origin = 0.5 * (lo + hi);
    double volume = 0.0;
    glm::dvec3 moment(0.0);
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = glm::dvec3(mesh.positions[mesh.indices[t]]) - origin;
        const glm::dvec3 b = glm::dvec3(mesh.positions[mesh.indices[t + 1]]) - origin;
        const glm::dvec3 c = glm::dvec3(mesh.positions[mesh.indices[t + 2]]) - origin;
        const double v = glm::dot(a, glm::cross(b, c)) / 6.0;
        volume += v;
        moment += v * (a + b + c) / 4.0;
    }
    double reach = 0.0; // the bounding sphere around `origin`
    for (const glm::vec3& p : mesh.positions) {
        reach = std::max(reach, glm::length(glm::dvec3(p) - origin));
    }
    const double pi = std::numbers::pi;
    const double bounding_volume = 4.0 / 3.0 * pi * reach * reach * reach;
    if (!(volume > bounding_volume / 20.0)) {
        return std::nullopt;
    }
    return VolumeSphere{glm::vec3(origin + moment / volume),
                        static_cast<float>(std::cbrt(3.0 * volume / (4.0 * pi)))};
}

int select_lod(std::span<const float> errors, float pixels_per_unit, float max_error_pixels,
               int previous, float hysteresis) noexcept {
    int enter = 0;
    int keep = 0;
    for (std::size_t k = 0; k < errors.size(); ++k) {
        const float pixels = errors[k] * pixels_per_unit;
        if (pixels <= max_error_pixels * (1.0f - hysteresis)) {
            enter = static_cast<int>(k) + 1;
        }
        if (pixels <= max_error_pixels) {
            keep = static_cast<int>(k) + 1;
        }
    }
    return std::max(enter, std::min(previous, keep));
}

} // namespace orrery::render
