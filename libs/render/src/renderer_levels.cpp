// Renderer's per-frame bounds and levels: each draw's world bounding sphere and winding, the
// level of detail (or impostor) it is drawn at, and the sphere around everything drawn.

#include "renderer_impl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <orrery/render/culling.hpp>
#include <orrery/render/lod.hpp>

namespace orrery::render {

using namespace detail; // renderer_impl.hpp's shared types and constants

void Renderer::Impl::compute_spheres(const FrameInput& frame) {
    spheres.resize(frame.draws.size());
    draw_mirrored.resize(frame.draws.size());
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        spheres[i] = transform_sphere(bounds[frame.draws[i].mesh], frame.draws[i].world);
        draw_mirrored[i] = mirrors(frame.draws[i].world) ? 1 : 0;
    }
}

void Renderer::Impl::select_levels(const FrameInput& frame, const ViewOptions& view, int width,
                                   int height) {
    // The level of each draw from its size on screen (select_lod()): the pixels one model unit
    // covers at the near side of its bounding sphere (perspective: the projection's scale over
    // the clip w there; orthographic: the same everywhere). A sphere reaching the camera plane
    // gets the full mesh. The hysteresis remembers each draw's level by its index: a frame with
    // another number of draws starts from the full meshes.
    if (draw_levels.size() != frame.draws.size()) {
        draw_levels.assign(frame.draws.size(), 0);
    }
    const glm::mat4& projection = frame.camera.projection;
    const glm::mat4 clip_from_world = projection * frame.camera.view;
    const float pixels_per_clip_unit =
        0.5f * std::max(std::abs(projection[0][0]) * static_cast<float>(width),
                        std::abs(projection[1][1]) * static_cast<float>(height));
    const float w_per_distance = std::abs(projection[2][3]); // 1 perspective, 0 orthographic
    point_scale = pixels_per_clip_unit;
    const bool lod = view.lod && view.look == Look::Modern && !view.wireframe;
    // Impostors are points, which the explode and normals geometry shaders do not take.
    const bool impostors = lod && view.impostor_pixels > 0.0f && view.explode == 0.0f &&
                           !view.force_geometry_stage && !view.normals;
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const DrawItem& draw = frame.draws[i];
        const Lods& chain = lods[draw.mesh];
        int level = 0;
        if (lod && (!chain.errors.empty() || chain.impostor) && bounds[draw.mesh].radius > 0.0f) {
            const BoundingSphere& sphere = spheres[i];
            const float w = (clip_from_world * glm::vec4(sphere.center, 1.0f)).w -
                            w_per_distance * sphere.radius;
            if (w > 0.0f) {
                const float diameter = 2.0f * sphere.radius * pixels_per_clip_unit / w;
                const float limit = draw_levels[i] == impostor_level
                                        ? view.impostor_pixels
                                        : view.impostor_pixels * (1.0f - lod_hysteresis);
                if (impostors && chain.impostor && diameter < limit) {
                    level = impostor_level;
                } else {
                    const int previous = draw_levels[i] == impostor_level
                                             ? static_cast<int>(chain.errors.size())
                                             : draw_levels[i];
                    const float scale = sphere.radius / bounds[draw.mesh].radius;
                    level = select_lod(chain.errors, scale * pixels_per_clip_unit / w,
                                       view.lod_error_pixels, previous, lod_hysteresis);
                }
            }
        }
        draw_levels[i] = static_cast<std::uint8_t>(level);
    }
}

detail::Bounds Renderer::Impl::world_bounds(const FrameInput& frame) const {
    // The box around every draw's bounding sphere, then the sphere around that box.
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    for (const BoundingSphere& world : spheres) {
        lo = glm::min(lo, world.center - world.radius);
        hi = glm::max(hi, world.center + world.radius);
    }
    if (frame.draws.empty()) {
        return {};
    }
    return {0.5f * (lo + hi), 0.5f * glm::length(hi - lo)};
}

} // namespace orrery::render
