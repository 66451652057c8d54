#include "mesh_checks.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <tuple>

#include <glm/geometric.hpp>

namespace orrery::test {

namespace {

template <class V>
bool finite(const V& v) {
    for (int i = 0; i < V::length(); ++i) {
        if (!std::isfinite(v[i])) {
            return false;
        }
    }
    return true;
}

glm::dvec3 pos(const geometry::MeshData& m, std::size_t k) {
    return glm::dvec3(m.positions[m.indices[k]]);
}

} // namespace

std::string check_attributes(const geometry::MeshData& mesh) {
    if (auto s = geometry::validate(mesh); !s) {
        return s.error().describe();
    }
    std::ostringstream out;
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        const auto& p = mesh.positions[i];
        const auto& n = mesh.normals[i];
        const auto& t = mesh.uvs[i];
        if (!finite(p) || !finite(n) || !finite(t)) {
            out << "vertex " << i << " is not finite";
            return out.str();
        }
        if (std::abs(glm::length(n) - 1.0f) > 1e-5f) {
            out << "vertex " << i << " normal length " << glm::length(n);
            return out.str();
        }
        if (t.x < 0.0f || t.x > 1.0f || t.y < 0.0f || t.y > 1.0f) {
            out << "vertex " << i << " uv (" << t.x << ", " << t.y << ") outside [0,1]";
            return out.str();
        }
        if (mesh.has_tangents()) {
            const auto& tg = mesh.tangents[i];
            const glm::vec3 txyz(tg);
            if (!finite(tg) || std::abs(glm::length(txyz) - 1.0f) > 1e-5f ||
                std::abs(std::abs(tg.w) - 1.0f) > 0.0f || std::abs(glm::dot(txyz, n)) > 1e-4f) {
                out << "vertex " << i << " tangent (" << tg.x << ", " << tg.y << ", " << tg.z
                    << ", " << tg.w << ") is not unit, +-1, orthogonal to the normal";
                return out.str();
            }
        }
    }
    return {};
}

std::string check_winding(const geometry::MeshData& mesh, float min_dot) {
    std::ostringstream out;
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        const glm::dvec3 a = pos(mesh, k);
        const glm::dvec3 face = glm::cross(pos(mesh, k + 1) - a, pos(mesh, k + 2) - a);
        const double len = glm::length(face);
        if (!(len > 0.0)) {
            out << "triangle " << k / 3 << " is degenerate";
            return out.str();
        }
        for (std::size_t c = 0; c < 3; ++c) {
            const glm::dvec3 n(mesh.normals[mesh.indices[k + c]]);
            const double d = glm::dot(face / len, n);
            if (!(d > static_cast<double>(min_dot))) {
                out << "triangle " << k / 3 << " corner " << c << " (vertex " << mesh.indices[k + c]
                    << "): normal disagrees with the winding, dot " << d;
                return out.str();
            }
        }
    }
    return {};
}

std::string check_tangent_frame(const geometry::MeshData& mesh) {
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        const glm::dvec3 a = pos(mesh, k);
        const glm::dvec3 e1 = pos(mesh, k + 1) - a;
        const glm::dvec3 e2 = pos(mesh, k + 2) - a;
        const glm::dvec2 ta(mesh.uvs[mesh.indices[k]]);
        const glm::dvec2 d1 = glm::dvec2(mesh.uvs[mesh.indices[k + 1]]) - ta;
        const glm::dvec2 d2 = glm::dvec2(mesh.uvs[mesh.indices[k + 2]]) - ta;
        const double det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-12) {
            continue;
        }
        const glm::dvec3 face_t = (d2.y * e1 - d1.y * e2) / det;
        const glm::dvec3 face_b = (d1.x * e2 - d2.x * e1) / det;
        for (std::size_t c = 0; c < 3; ++c) {
            const auto v = mesh.indices[k + c];
            const glm::dvec3 t(mesh.tangents[v]);
            const glm::dvec3 b = glm::cross(glm::dvec3(mesh.normals[v]), t) *
                                 static_cast<double>(mesh.tangents[v].w);
            if (!(glm::dot(t, face_t) > 0.0) || !(glm::dot(b, face_b) > 0.0)) {
                std::ostringstream out;
                out << "triangle " << k / 3 << " corner " << c << " (vertex " << v
                    << "): tangent frame disagrees with the UV map";
                return out.str();
            }
        }
    }
    return {};
}

std::string check_on_surface(const geometry::MeshData& mesh,
                             const std::function<double(const glm::dvec3&)>& distance, double tol) {
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        const glm::dvec3 p(mesh.positions[i]);
        const double d = distance(p);
        if (!(std::abs(d) <= tol)) {
            std::ostringstream out;
            out << "vertex " << i << " (" << p.x << ", " << p.y << ", " << p.z << ") is " << d
                << " from the surface";
            return out.str();
        }
    }
    return {};
}

std::string check_closed(const geometry::MeshData& mesh, long& euler) {
    // Merge by exact bit pattern: the generators make coincident vertices bit-identical.
    std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t> ids;
    std::vector<std::uint32_t> id(mesh.vertex_count());
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        glm::vec3 p = mesh.positions[i];
        for (int c = 0; c < 3; ++c) {
            if (p[c] == 0.0f) {
                p[c] = 0.0f; // -0 and +0 are the same point
            }
        }
        std::uint32_t bits[3];
        std::memcpy(bits, &p, sizeof bits);
        const auto key = std::make_tuple(bits[0], bits[1], bits[2]);
        id[i] = ids.try_emplace(key, static_cast<std::uint32_t>(ids.size())).first->second;
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    std::size_t faces = 0;
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        const std::uint32_t v[3] = {id[mesh.indices[k]], id[mesh.indices[k + 1]],
                                    id[mesh.indices[k + 2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
            std::ostringstream out;
            out << "triangle " << k / 3 << " collapses once positions are merged";
            return out.str();
        }
        ++faces;
        for (int e = 0; e < 3; ++e) {
            ++directed[{v[e], v[(e + 1) % 3]}];
        }
    }
    std::size_t edges = 0;
    for (const auto& [edge, count] : directed) {
        std::ostringstream out;
        if (count != 1) {
            out << "directed edge " << edge.first << "->" << edge.second << " used " << count
                << " times (inconsistent orientation or non-manifold)";
            return out.str();
        }
        const auto twin = directed.find({edge.second, edge.first});
        if (twin == directed.end()) {
            out << "edge " << edge.first << "->" << edge.second << " has no opposite (a hole)";
            return out.str();
        }
        ++edges;
    }
    euler = static_cast<long>(ids.size()) - static_cast<long>(edges / 2) + static_cast<long>(faces);
    return {};
}

double surface_area(const geometry::MeshData& mesh) {
    double area = 0.0;
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        const glm::dvec3 a = pos(mesh, k);
        area += 0.5 * glm::length(glm::cross(pos(mesh, k + 1) - a, pos(mesh, k + 2) - a));
    }
    return area;
}

double signed_volume(const geometry::MeshData& mesh) {
    double volume = 0.0;
    for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
        volume += glm::dot(pos(mesh, k), glm::cross(pos(mesh, k + 1), pos(mesh, k + 2))) / 6.0;
    }
    return volume;
}

} // namespace orrery::test
