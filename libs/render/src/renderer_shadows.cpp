// Renderer's shadow casters: per depth map the draws that reach it, packed as runs of one mesh,
// compared with the frame before (to keep the maps), and drawn by ShadowPass.

#include "renderer_impl.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <cstring>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <orrery/render/culling.hpp>

namespace orrery::render {

using namespace detail; // renderer_impl.hpp's shared types and constants

bool Renderer::Impl::faces_away(const DrawItem& draw, int level, const BoundingSphere& sphere,
                                glm::vec3 light) const {
    const BoundingSphere& ball = inner_ball(draw.mesh, level);
    const glm::vec3 to_light = light - sphere.center;
    if (ball.radius <= 0.0f || glm::dot(to_light, to_light) >= sphere.radius * sphere.radius) {
        return false; // no inner ball, or the light outside the bounding sphere
    }
    // The passes cull by the winding the world matrix leaves (mirrored draws take clockwise
    // front faces), so a triangle seen from behind in model space is culled for any invertible
    // matrix.
    if (glm::determinant(glm::mat3(draw.world)) == 0.0f) {
        return false;
    }
    const glm::vec3 local = glm::vec3(glm::inverse(draw.world) * glm::vec4(light, 1.0f));
    return glm::distance(local, ball.center) < ball.radius;
}

void Renderer::Impl::pack_shadow_casters(const FrameInput& frame,
                                         std::span<const detail::ShadowPass::View> maps) {
    // Each map draws only the casters whose bounding sphere touches its frustum (conservative,
    // as the camera's culling): a point light's caster lands in one or two of the six faces,
    // not in all of them. Casters outside the camera's view are kept: they may cast into it.
    // A caster that wholly faces away from a spot or point light inside it (the demo's sun
    // around its light) is left out of that light's maps: the pass draws front faces only, so
    // it would draw nothing there but cost its vertices, and keep every face of the cube busy.
    shadow_instance_data.clear();
    shadow_runs.clear();
    view_runs.clear();
    view_impostor_runs.clear();
    view_covers.clear();
    // Per draw, once for every map: where it can write (its bounding sphere, or an impostor's
    // reach) and the rank of its run key (mesh, mirroring, level) among the frame's distinct
    // keys. A map's casters, found in draw order, are then grouped by a counting sort on the
    // ranks: the order std::sort would give (key, then draw index), without sorting per map.
    const std::size_t count = frame.draws.size();
    caster_reach.resize(count);
    caster_keys.resize(count);
    caster_rank.resize(count);
    distinct_keys.clear();
    for (std::size_t i = 0; i < count; ++i) {
        const bool impostor = draw_levels[i] == impostor_level;
        caster_reach[i] = impostor ? transform_sphere(lods[frame.draws[i].mesh].impostor_reach,
                                                      frame.draws[i].world)
                                   : spheres[i];
        // Impostors last (bit 63), so that each map's runs are its meshes' and then its
        // impostors'.
        const std::uint64_t key = (impostor ? std::uint64_t{1} << 63 : 0u) |
                                  static_cast<std::uint64_t>(frame.draws[i].mesh) << 4 |
                                  (draw_mirrored[i] != 0 ? 8u : 0u) |
                                  static_cast<std::uint64_t>(draw_levels[i]);
        caster_keys[i] = key;
        if (distinct_keys.empty() || distinct_keys.back() != key) {
            distinct_keys.push_back(key); // neighbours mostly share one; duplicates go below
        }
    }
    std::sort(distinct_keys.begin(), distinct_keys.end());
    distinct_keys.erase(std::unique(distinct_keys.begin(), distinct_keys.end()),
                        distinct_keys.end());
    for (std::size_t i = 0; i < count; ++i) {
        caster_rank[i] = static_cast<std::uint32_t>(
            std::lower_bound(distinct_keys.begin(), distinct_keys.end(), caster_keys[i]) -
            distinct_keys.begin());
    }
    for (const detail::ShadowPass::View& map : maps) {
        view_runs.push_back(static_cast<std::uint32_t>(shadow_runs.size()));
        const Frustum frustum(map.view_projection);
        caster_found.clear();
        rank_starts.assign(distinct_keys.size() + 1, 0);
        NdcRect& cover = view_covers.emplace_back();
        for (std::size_t i = 0; i < count; ++i) {
            if (!frustum.outside(spheres[i]) &&
                !(map.linear &&
                  faces_away(frame.draws[i], draw_levels[i], spheres[i], map.light_position))) {
                caster_found.push_back(static_cast<std::uint32_t>(i));
                ++rank_starts[caster_rank[i] + 1];
                cover.unite(projected_rect(caster_reach[i], map.view_projection));
            }
        }
        for (std::size_t r = 1; r < rank_starts.size(); ++r) {
            rank_starts[r] += rank_starts[r - 1];
        }
        caster_order.resize(caster_found.size());
        for (const std::uint32_t index : caster_found) {
            caster_order[rank_starts[caster_rank[index]]++] = index;
        }
        for (const std::uint32_t index : caster_order) {
            const DrawItem& draw = frame.draws[index];
            const int level = draw_levels[index];
            const bool mirrored = draw_mirrored[index] != 0;
            const auto slot = static_cast<std::uint32_t>(shadow_instance_data.size());
            if (shadow_runs.size() == view_runs.back() || shadow_runs.back().mesh != draw.mesh ||
                shadow_runs.back().level != level || shadow_runs.back().mirrored != mirrored) {
                shadow_runs.push_back({draw.mesh, level, mirrored, slot, slot});
            }
            ++shadow_runs.back().end;
            Instance& instance = shadow_instance_data.emplace_back();
            for (int c = 0; c < 4; ++c) {
                instance.world[c] = draw.world[c];
            }
            for (glm::vec3& column : instance.normal_matrix) {
                column = glm::vec3(0.0f);
            }
            instance.object = 0;
        }
        std::uint32_t first_impostor = view_runs.back();
        while (first_impostor < shadow_runs.size() &&
               shadow_runs[first_impostor].level != impostor_level) {
            ++first_impostor;
        }
        view_impostor_runs.push_back(first_impostor);
    }
    view_runs.push_back(static_cast<std::uint32_t>(shadow_runs.size()));
}

bool Renderer::Impl::shadow_casters_unchanged(std::span<const detail::ShadowPass::View> maps) {
    // The maps hold last frame's depths; they are still right when every map looks the same way
    // at the same casters (meshes and world matrices, bit for bit).
    const auto same_view = [](const detail::ShadowPass::View& a,
                              const detail::ShadowPass::View& b) {
        return a.view_projection == b.view_projection && a.texture == b.texture &&
               a.layer == b.layer && a.size == b.size && a.linear == b.linear &&
               a.light_position == b.light_position && a.inverse_far == b.inverse_far;
    };
    const bool same =
        std::equal(maps.begin(), maps.end(), previous_shadow_views.begin(),
                   previous_shadow_views.end(), same_view) &&
        shadow_runs == previous_shadow_runs &&
        shadow_instance_data.size() == previous_shadow_instance_data.size() &&
        std::equal(shadow_instance_data.begin(), shadow_instance_data.end(),
                   previous_shadow_instance_data.begin(), [](const Instance& a, const Instance& b) {
                       return std::memcmp(&a, &b, sizeof(Instance)) == 0;
                   });
    previous_shadow_views.assign(maps.begin(), maps.end());
    std::swap(shadow_runs, previous_shadow_runs);
    std::swap(shadow_instance_data, previous_shadow_instance_data);
    return same;
}

void Renderer::Impl::draw_shadow_maps(const FrameInput& frame, const ViewOptions& view) {
    const std::span<const detail::ShadowPass::View> maps =
        shadows.prepare(frame, view, world_bounds(frame));
    if (maps.empty()) {
        shadows.draw({}, {}, false, stats);
        return;
    }
    if (timer != nullptr) {
        timer->begin(Pass::Shadow); // the packing and the upload count too
    }
    pack_shadow_casters(frame, maps);
    const bool reuse = shadow_casters_unchanged(maps);
    // After the comparison the current casters are the `previous_` vectors.
    const std::vector<Instance>& casters = previous_shadow_instance_data;
    const std::vector<ShadowRun>& runs = previous_shadow_runs;
    if (!reuse && !casters.empty()) {
        shadow_instances.write(std::as_bytes(std::span(casters)));
    }
    shadows.draw(
        [&](std::size_t map, detail::ShadowPass::Casters kind) {
            // The bound depth program gets the world matrices as the instance attributes.
            // A map's runs are its meshes', then its impostors' (pack_shadow_casters()).
            const bool impostor = kind == detail::ShadowPass::Casters::Impostors;
            const std::uint32_t begin = impostor ? view_impostor_runs[map] : view_runs[map];
            const std::uint32_t end = impostor ? view_runs[map + 1] : view_impostor_runs[map];
            std::size_t calls = 0;
            for (std::uint32_t r = begin; r < end; ++r) {
                const ShadowRun& run = runs[r];
                const GpuMesh& mesh = level_mesh(run.mesh, run.level);
                glVertexArrayVertexBuffer(mesh.vertex_array(), instance_binding,
                                          shadow_instances.id(), 0, sizeof(Instance));
                glBindVertexArray(mesh.vertex_array());
                glUniform1i(impostor_uniform, impostor ? 1 : 0);
                glFrontFace(run.mirrored ? GL_CW : GL_CCW); // as for_each_run()
                glDrawElementsInstancedBaseInstance(
                    impostor ? GL_POINTS : GL_TRIANGLES,
                    static_cast<GLsizei>(impostor ? 1 : mesh.index_count()), GL_UNSIGNED_INT,
                    nullptr, static_cast<GLsizei>(run.end - run.begin),
                    static_cast<GLuint>(run.begin));
                if (!impostor) {
                    stats.shadow_triangles += (run.end - run.begin) * mesh.index_count() / 3;
                }
                ++calls;
            }
            return calls;
        },
        [&](std::size_t map) { return view_covers[map]; }, reuse, stats);
    glFrontFace(GL_CCW);
    if (timer != nullptr) {
        timer->end(Pass::Shadow);
    }
}

} // namespace orrery::render
