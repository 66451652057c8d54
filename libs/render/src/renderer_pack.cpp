// Renderer's packing of a frame for the camera's pass: culled, sorted into runs of one mesh and
// texture array, the runs' instance and material data, the lights in view space.

#include "renderer_impl.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace orrery::render {

using namespace detail; // renderer_impl.hpp's shared types and constants

void Renderer::Impl::pack_objects(const FrameInput& frame, const ViewOptions& view) {
    // The course look draws from its own arrays (TexelEncoding::Raw), laid out by their sizes.
    const TexelEncoding encoding =
        view.look == Look::Course ? TexelEncoding::Raw : TexelEncoding::Srgb;
    const glm::mat4& view_matrix = frame.camera.view;
    const std::size_t count = frame.draws.size();
    // Culling: a draw whose bounding sphere (grown by the explode offset, which moves triangles
    // that far, and by the normals view's line length) lies wholly outside the frustum is left
    // out.
    const Frustum frustum(frame.camera.projection * view_matrix);
    const float grow =
        std::abs(view.explode) + (view.normals ? std::abs(view.normal_length) : 0.0f);
    order.clear();
    run_keys.resize(count);
    emissive_textures = false;
    for (std::size_t i = 0; i < count; ++i) {
        const DrawItem& draw = frame.draws[i];
        if (view.culling) {
            BoundingSphere sphere = spheres[i];
            sphere.radius += grow;
            if (frustum.outside(sphere)) {
                ++stats.objects_culled;
                stats.triangles_culled += meshes[draw.mesh].index_count() / 3;
                continue;
            }
        }
        const int level = draw_levels[i];
        if (level == impostor_level) {
            ++stats.lod_objects;
            ++stats.impostors;
            stats.lod_triangles_saved += meshes[draw.mesh].index_count() / 3;
        } else if (level > 0) {
            ++stats.lod_objects;
            stats.lod_triangles_saved +=
                (meshes[draw.mesh].index_count() - level_mesh(draw.mesh, level).index_count()) / 3;
        }
        // Blended objects go after all the others (bit 63), then by LOD level (bits 60-62),
        // winding (59: a mirroring world matrix), mesh (28-58; a renderer holds far fewer than
        // 2^31 meshes), then texture arrays (0-27: texture_groups()).
        run_keys[i] = (static_cast<std::uint64_t>(blended(draw) ? 1 : 0) << 63) |
                      (static_cast<std::uint64_t>(level) << 60) |
                      (static_cast<std::uint64_t>(draw_mirrored[i]) << 59) |
                      (static_cast<std::uint64_t>(draw.mesh & 0x7FFFFFFFu) << 28) |
                      texture_groups(draw.material, encoding);
        order.push_back(static_cast<std::uint32_t>(i));
        emissive_textures = emissive_textures || draw.material.emissive_layer >= 0;
    }
    // Sorted by blending, mesh, then texture array (stable: equal keys keep submission order),
    // so each run is one contiguous range of slots: one instanced draw per run.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return run_keys[a] < run_keys[b]; });
    sort_blended(frame);
    const std::size_t drawn = order.size();
    instance_data.resize(drawn);
    material_data.resize(drawn * material_texels);
    for (std::size_t slot = 0; slot < drawn; ++slot) {
        const DrawItem& draw = frame.draws[order[slot]];
        Instance& instance = instance_data[slot];
        for (int c = 0; c < 4; ++c) {
            instance.world[c] = draw.world[c];
        }
        const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(view_matrix * draw.world));
        for (int c = 0; c < 3; ++c) {
            instance.normal_matrix[c] = normal_matrix[c];
        }
        instance.object = static_cast<std::int32_t>(slot);
        const Material& m = draw.material;
        const int layer =
            m.texture_layer >= 0 ? textures.slot(m.texture_layer, encoding).layer : -1;
        glm::vec4* mt = &material_data[slot * material_texels];
        mt[0] = rgb(m.diffuse, m.shininess);
        mt[1] = rgb(m.ambient, static_cast<float>(layer));
        // The alpha rule for mesh.frag: -1 opaque, -2 blend, else the mask's cutoff.
        const float alpha_rule = m.alpha_mode == AlphaMode::Opaque  ? -1.0f
                                 : m.alpha_mode == AlphaMode::Blend ? -2.0f
                                                                    : m.alpha_cutoff;
        mt[2] = rgb(m.specular, m.opacity);
        mt[3] = rgb(m.emissive, alpha_rule);
        // The object id for picking (DrawItem::id, else the draw index + 1), exact in a float up
        // to 2^24.
        const std::uint32_t id = draw.id != 0 ? draw.id : order[slot] + 1;
        const int emissive_layer =
            m.emissive_layer >= 0 ? textures.slot(m.emissive_layer).layer : -1;
        mt[4] = glm::vec4(static_cast<float>(id), static_cast<float>(emissive_layer), 0.0f, 0.0f);
    }
    if (drawn > 0) {
        instances.write(std::as_bytes(std::span(instance_data)));
        materials.update(material_data);
    }
}

// The run key's texture part: the base colour's array (in the look's encoding) in bits 0-13, the
// emissive texture's (always sRGB) in bits 14-27 (texture_group_bits; 0 without a texture).
std::uint32_t Renderer::Impl::texture_groups(const Material& m, TexelEncoding encoding) const {
    const auto group = [&](int layer, TexelEncoding e) {
        return layer >= 0 ? static_cast<std::uint32_t>(textures.slot(layer, e).group) : 0u;
    };
    return group(m.texture_layer, encoding) | group(m.emissive_layer, TexelEncoding::Srgb)
                                                  << texture_group_bits;
}

// The blended draws, the tail of `order` (run key bit 63), back to front: by the view-space depth
// of their bounding sphere's centre, farthest first (stable: equal depths keep the submission
// order), so that source-over composes them as they are seen. Neighbours with equal run keys
// still share one instanced draw, which draws its instances in order.
void Renderer::Impl::sort_blended(const FrameInput& frame) {
    const auto first = std::partition_point(
        order.begin(), order.end(), [&](std::uint32_t i) { return (run_keys[i] >> 63) == 0; });
    if (order.end() - first < 2) {
        return;
    }
    view_depth.resize(frame.draws.size());
    for (auto it = first; it != order.end(); ++it) {
        const DrawItem& draw = frame.draws[*it];
        const glm::vec3 centre = transform_sphere(bounds[draw.mesh], draw.world).center;
        // View space looks down -z: the farther, the more negative.
        view_depth[*it] = (frame.camera.view * glm::vec4(centre, 1.0f)).z;
    }
    std::stable_sort(first, order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return view_depth[a] < view_depth[b];
    });
}

void Renderer::Impl::pack_lights(const FrameInput& frame) {
    // Lights go to view space once per frame, not once per fragment.
    const glm::mat4& view_matrix = frame.camera.view;
    const glm::mat3 view3(view_matrix);
    LightBlock& lb = light_block;
    lb.counts = glm::ivec4(static_cast<int>(frame.point_lights.size()),
                           static_cast<int>(frame.directional_lights.size()),
                           static_cast<int>(frame.spot_lights.size()), 0);
    light_counts = glm::ivec3(lb.counts);
    lb.global_ambient = rgb(frame.ambient_light);
    const auto attenuation = [](const Attenuation& a) {
        return glm::vec4(a.constant, a.linear, a.quadratic, 0.0f);
    };
    const auto safe_normalize = [](glm::vec3 v) {
        const float len = glm::length(v);
        return len > 0.0f ? v / len : v;
    };
    for (std::size_t i = 0; i < frame.point_lights.size(); ++i) {
        const PointLight& l = frame.point_lights[i];
        lb.points[i] = {view_matrix * glm::vec4(l.position, 1.0f), rgb(l.colors.ambient),
                        rgb(l.colors.diffuse), rgb(l.colors.specular), attenuation(l.attenuation)};
    }
    for (std::size_t i = 0; i < frame.directional_lights.size(); ++i) {
        const DirectionalLight& l = frame.directional_lights[i];
        lb.directionals[i] = {glm::vec4(safe_normalize(view3 * l.direction), 0.0f),
                              rgb(l.colors.ambient), rgb(l.colors.diffuse), rgb(l.colors.specular)};
    }
    for (std::size_t i = 0; i < frame.spot_lights.size(); ++i) {
        const SpotLight& l = frame.spot_lights[i];
        const float inner = std::cos(glm::radians(l.inner_cutoff));
        const float outer = std::cos(glm::radians(l.outer_cutoff));
        lb.spots[i] = {view_matrix * glm::vec4(l.position, 1.0f),
                       glm::vec4(safe_normalize(view3 * l.direction), 0.0f),
                       rgb(l.colors.ambient),
                       rgb(l.colors.diffuse),
                       rgb(l.colors.specular),
                       attenuation(l.attenuation),
                       glm::vec4(inner, outer, 0.0f, 0.0f)};
    }
    lights.write(std::as_bytes(std::span(&lb, 1)));
}

} // namespace orrery::render
