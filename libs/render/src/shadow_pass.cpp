#include "shadow_pass.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

namespace orrery::render::detail {

namespace {

constexpr unsigned binding_shadows = 1; // layout(std140, binding = 1) in shadows.frag
constexpr unsigned unit_maps_2d = 4;
constexpr unsigned unit_maps_cube = 5;
constexpr float max_spot_fov_degrees = 170.0f;

static_assert(sizeof(Map2DStd140) == 112 && sizeof(MapCubeStd140) == 32);
static_assert(sizeof(ShadowBlock) ==
              64 + 16 * max_lights_per_kind + 112 * max_shadow_maps + 32 * max_shadow_maps);

glm::vec3 unit(glm::vec3 v) {
    const float length = glm::length(v);
    return length > 0.0f ? v / length : glm::vec3(0.0f, 1.0f, 0.0f);
}

// An up vector not parallel to `axis`.
glm::vec3 up_for(glm::vec3 axis) {
    return std::abs(axis.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
}

GlTexture depth_array(GLenum target, int size, int layers, std::string_view label) {
    GlTexture texture = GlTexture::create(label, target);
    glTextureStorage3D(texture.id(), 1, GL_DEPTH_COMPONENT32F, size, size, layers);
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(texture.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    return texture;
}

} // namespace

TexelRect texel_rect(const NdcRect& rect, int size) noexcept {
    if (rect.empty()) {
        return {};
    }
    const auto texel = [&](float ndc, bool upper) {
        const float t = (ndc * 0.5f + 0.5f) * static_cast<float>(size);
        const float edge = upper ? std::ceil(t) + 1.0f : std::floor(t) - 1.0f;
        return static_cast<int>(std::clamp(edge, 0.0f, static_cast<float>(size)));
    };
    return {texel(rect.lo.x, false), texel(rect.lo.y, false), texel(rect.hi.x, true),
            texel(rect.hi.y, true)};
}

Result<ShadowPass> ShadowPass::create(const RendererOptions& options) {
    if (options.shadow_map_size < 16 || options.point_shadow_map_size < 16) {
        throw PreconditionError(fmt::format("render::Renderer::create(): expected shadow map sizes "
                                            ">= 16, got {} and {}",
                                            options.shadow_map_size,
                                            options.point_shadow_map_size));
    }
    ShadowPass pass;
    pass.options_ = options;
    const ShaderLibrary& library = render_shaders();
    // Both can draw sphere impostors (IMPOSTOR, impostor.vert), switched per run by u_Impostor.
    auto depth =
        Program::compile(library, {"shadow_depth.vert", "impostor.vert", "shadow_depth.frag"},
                         {"IMPOSTOR"}, "shadow depth");
    if (!depth) {
        return depth.error();
    }
    auto linear =
        Program::compile(library, {"shadow_depth.vert", "impostor.vert", "shadow_depth.frag"},
                         {"IMPOSTOR", "LINEAR_DEPTH"}, "shadow depth (distance)");
    if (!linear) {
        return linear.error();
    }
    // Impostors into distance maps: the point's one distance (its centre's) as its rasterised
    // depth, so that the fragment shader writes no depth (POINT_DEPTH).
    auto points = Program::compile(
        library, {"shadow_depth.vert", "impostor.vert", "shadow_depth.frag"},
        {"IMPOSTOR", "LINEAR_DEPTH", "POINT_DEPTH"}, "shadow depth (distance, impostors)");
    if (!points) {
        return points.error();
    }
    pass.depth_ = std::move(*depth);
    pass.linear_depth_ = std::move(*linear);
    pass.linear_points_ = std::move(*points);
    pass.block_ = Buffer::create("shadow block");
    ShadowBlock empty{};
    for (glm::ivec4& slot : empty.slots) {
        slot = glm::ivec4(-1);
    }
    pass.block_.set_data(std::as_bytes(std::span(&empty, 1)), true);
    // Placeholders of one 1x1 layer (a cube: six), so the samplers always have complete textures
    // behind them; the first frame with shadows makes the real ones (capacity stays 0). Full-size
    // placeholders cost 40 MB that llvmpipe zero-fills at creation: 11 % of the demo's start-up
    // (perf), most of it for the directional/spot array the demo never uses.
    pass.maps_2d_ = depth_array(GL_TEXTURE_2D_ARRAY, 1, 1, "shadow maps (directional, spot)");
    pass.maps_cube_ = depth_array(GL_TEXTURE_CUBE_MAP_ARRAY, 1, 6, "shadow maps (point)");
    return pass;
}

void ShadowPass::count(const FrameInput& frame, const ViewOptions& view, int& maps_2d,
                       int& maps_cube) {
    maps_2d = 0;
    maps_cube = 0;
    if (!view.shadows) {
        return;
    }
    for (const auto& l : frame.directional_lights) {
        maps_2d += l.shadows ? 1 : 0;
    }
    for (const auto& l : frame.spot_lights) {
        maps_2d += l.shadows ? 1 : 0;
    }
    for (const auto& l : frame.point_lights) {
        maps_cube += l.shadows ? 1 : 0;
    }
}

namespace {

// A depth-only framebuffer on each of `layers` layers of `texture`.
std::vector<GlFramebuffer> layer_framebuffers(const GlTexture& texture, int layers,
                                              std::string_view label) {
    std::vector<GlFramebuffer> framebuffers;
    framebuffers.reserve(static_cast<std::size_t>(layers));
    for (int layer = 0; layer < layers; ++layer) {
        GlFramebuffer& framebuffer = framebuffers.emplace_back(GlFramebuffer::create(label));
        glNamedFramebufferDrawBuffer(framebuffer.id(), GL_NONE);
        glNamedFramebufferReadBuffer(framebuffer.id(), GL_NONE);
        glNamedFramebufferTextureLayer(framebuffer.id(), GL_DEPTH_ATTACHMENT, texture.id(), 0,
                                       layer);
    }
    return framebuffers;
}

} // namespace

void ShadowPass::ensure_capacity(int maps_2d, int maps_cube) {
    if (maps_2d > capacity_2d_) {
        maps_2d_ = depth_array(GL_TEXTURE_2D_ARRAY, options_.shadow_map_size, maps_2d,
                               "shadow maps (directional, spot)");
        framebuffers_2d_ = layer_framebuffers(maps_2d_, maps_2d, "shadow map (directional, spot)");
        capacity_2d_ = maps_2d;
        dirty_2d_.assign(static_cast<std::size_t>(maps_2d),
                         {0, 0, options_.shadow_map_size, options_.shadow_map_size});
    }
    if (maps_cube > capacity_cube_) {
        maps_cube_ = depth_array(GL_TEXTURE_CUBE_MAP_ARRAY, options_.point_shadow_map_size,
                                 6 * maps_cube, "shadow maps (point)");
        framebuffers_cube_ = layer_framebuffers(maps_cube_, 6 * maps_cube, "shadow map (point)");
        capacity_cube_ = maps_cube;
        dirty_cube_.assign(static_cast<std::size_t>(6 * maps_cube),
                           {0, 0, options_.point_shadow_map_size, options_.point_shadow_map_size});
    }
}

std::span<const ShadowPass::View>
ShadowPass::prepare(const FrameInput& frame, const ViewOptions& view, const Bounds& bounds) {
    views_.clear();
    int wanted_2d = 0;
    int wanted_cube = 0;
    count(frame, view, wanted_2d, wanted_cube);
    ShadowBlock& block = pending_;
    block = ShadowBlock{};
    for (glm::ivec4& slot : block.slots) {
        slot = glm::ivec4(-1);
    }
    if (wanted_2d + wanted_cube == 0) {
        return views_;
    }
    const int old_2d = capacity_2d_;
    const int old_cube = capacity_cube_;
    ensure_capacity(wanted_2d, wanted_cube);
    maps_new_ = maps_new_ || old_2d != capacity_2d_ || old_cube != capacity_cube_;

    block.view_to_world = glm::inverse(frame.camera.view);
    const float radius = std::max(bounds.radius, 1e-3f);

    int slot_2d = 0;
    for (std::size_t i = 0; i < frame.directional_lights.size(); ++i) {
        const DirectionalLight& l = frame.directional_lights[i];
        if (!l.shadows) {
            continue;
        }
        // An orthographic map over the bounding sphere, from 2 radii towards the light.
        const glm::vec3 towards = unit(l.direction);
        const glm::vec3 eye = bounds.centre + towards * (2.0f * radius);
        const float near = 0.5f * radius;
        const float far = 3.5f * radius;
        const glm::mat4 matrix = glm::ortho(-radius, radius, -radius, radius, near, far) *
                                 glm::lookAt(eye, bounds.centre, up_for(towards));
        views_.push_back({matrix, maps_2d_.id(), slot_2d, options_.shadow_map_size, false,
                          glm::vec3(0.0f), 0.0f});
        block.maps_2d[slot_2d] = {
            matrix, glm::vec4(eye, 1.0f), glm::vec4(-towards, 0.0f),
            glm::vec4(0.0f, near, 1.0f / (far - near),
                      2.0f * radius / static_cast<float>(options_.shadow_map_size))};
        block.slots[i].y = slot_2d++;
    }
    for (std::size_t i = 0; i < frame.spot_lights.size(); ++i) {
        const SpotLight& l = frame.spot_lights[i];
        if (!l.shadows) {
            continue;
        }
        const glm::vec3 axis = unit(l.direction);
        const float far = glm::length(l.position - bounds.centre) + radius;
        const float near = std::max(far * 1e-4f, 1e-4f);
        const float fov = std::min(2.0f * l.outer_cutoff, max_spot_fov_degrees);
        const glm::mat4 matrix =
            glm::perspective(glm::radians(std::max(fov, 1.0f)), 1.0f, near, far) *
            glm::lookAt(l.position, l.position + axis, up_for(axis));
        views_.push_back({matrix, maps_2d_.id(), slot_2d, options_.shadow_map_size, true,
                          l.position, 1.0f / far});
        const float footprint = 2.0f * std::tan(glm::radians(std::max(fov, 1.0f)) * 0.5f) /
                                static_cast<float>(options_.shadow_map_size);
        block.maps_2d[slot_2d] = {matrix, glm::vec4(l.position, 1.0f), glm::vec4(axis, 0.0f),
                                  glm::vec4(1.0f, 0.0f, 1.0f / far, footprint)};
        block.slots[i].z = slot_2d++;
    }
    int slot_cube = 0;
    for (std::size_t i = 0; i < frame.point_lights.size(); ++i) {
        const PointLight& l = frame.point_lights[i];
        if (!l.shadows) {
            continue;
        }
        const float far = glm::length(l.position - bounds.centre) + radius;
        const float near = std::max(far * 1e-4f, 1e-4f);
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, near, far);
        // GL's cube faces +X -X +Y -Y +Z -Z, each looked at with the up vector that makes the
        // rendered face match the cube map's orientation.
        const glm::vec3 axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                  {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
        for (int face = 0; face < 6; ++face) {
            const glm::mat4 matrix =
                projection * glm::lookAt(l.position, l.position + axes[face], ups[face]);
            views_.push_back({matrix, maps_cube_.id(), slot_cube * 6 + face,
                              options_.point_shadow_map_size, true, l.position, 1.0f / far});
        }
        block.maps_cube[slot_cube] = {
            glm::vec4(l.position, 1.0f),
            glm::vec4(1.0f / far, 0.0f, 0.0f,
                      2.0f / static_cast<float>(options_.point_shadow_map_size))};
        block.slots[i].x = slot_cube++;
    }
    return views_;
}

void ShadowPass::draw(const std::function<std::size_t(std::size_t, Casters)>& draw_view,
                      const std::function<NdcRect(std::size_t)>& cover, bool reuse,
                      RenderStats& stats) {
    if (views_.empty()) {
        // Nothing to draw: the block says so (every slot -1), written once until shadows return.
        if (!block_empty_) {
            block_.write(std::as_bytes(std::span(&pending_, 1)));
            block_empty_ = true;
        }
        return;
    }
    block_empty_ = false;
    stats.shadow_maps += views_.size();
    if (reuse && !maps_new_) {
        stats.shadow_maps_reused += views_.size();
    } else {
        // First every clear, then every draw: a clear of part of a texture waits (under
        // llvmpipe) for the work queued on that texture, which would otherwise be the face
        // drawn just before.
        const float one = 1.0f;
        covers_.clear();
        for (std::size_t v = 0; v < views_.size(); ++v) {
            const View& map = views_[v];
            std::vector<TexelRect>& dirty =
                map.texture == maps_cube_.id() ? dirty_cube_ : dirty_2d_;
            TexelRect& written = dirty[static_cast<std::size_t>(map.layer)];
            const TexelRect now = texel_rect(cover(v), map.size);
            stats.shadow_maps_empty += now.empty() ? 1u : 0u;
            if (!written.empty()) {
                glClearTexSubImage(map.texture, 0, written.x0, written.y0, map.layer,
                                   written.x1 - written.x0, written.y1 - written.y0, 1,
                                   GL_DEPTH_COMPONENT, GL_FLOAT, &one);
                stats.shadow_texels_cleared += written.area();
            }
            written = now;
            covers_.push_back(now);
        }
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        // Only faces that face the light cast shadows: a light inside a closed mesh (the demo's
        // sun) shines out of it, and a single-sided plane casts when its front is lit. The
        // lookup's bias keeps lit surfaces off their own depth.
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glEnable(GL_PROGRAM_POINT_SIZE);
        // Nothing may be written outside a view's cover: the next frame clears only that.
        glEnable(GL_SCISSOR_TEST);
        for (std::size_t v = 0; v < views_.size(); ++v) {
            const View& map = views_[v];
            const TexelRect& now = covers_[v];
            if (now.empty()) {
                continue;
            }
            const std::vector<GlFramebuffer>& framebuffers =
                map.texture == maps_cube_.id() ? framebuffers_cube_ : framebuffers_2d_;
            glBindFramebuffer(GL_FRAMEBUFFER,
                              framebuffers[static_cast<std::size_t>(map.layer)].id());
            glViewport(0, 0, map.size, map.size);
            glScissor(now.x0, now.y0, now.x1 - now.x0, now.y1 - now.y0);
            // Pixels of the map per clip-space unit, for impostors' points: the projection's y
            // scale (the length of the view-projection's second row, the view being rigid).
            const glm::mat4& vp = map.view_projection;
            const float point_scale = 0.5f * static_cast<float>(map.size) *
                                      glm::length(glm::vec3(vp[0][1], vp[1][1], vp[2][1]));
            // The meshes, then the impostors: into a distance map with a program of their own
            // (a depth map draws both with one, bound and set once).
            const Program* bound = nullptr;
            for (const Casters casters : {Casters::Meshes, Casters::Impostors}) {
                const Program& program = !map.linear                  ? depth_
                                         : casters == Casters::Meshes ? linear_depth_
                                                                      : linear_points_;
                if (&program != bound) {
                    program.use();
                    if (map.linear) {
                        program.set("u_LightPosition", map.light_position);
                        program.set("u_InverseFar", map.inverse_far);
                    }
                    program.set("u_LightViewProjection", vp);
                    program.set("u_PointScale", point_scale);
                    bound = &program;
                }
                stats.shadow_draw_calls += draw_view(v, casters);
            }
        }
        glDisable(GL_SCISSOR_TEST);
        maps_new_ = false;
    }
    block_.write(std::as_bytes(std::span(&pending_, 1)));
}

void ShadowPass::bind() const {
    block_.bind_uniform(binding_shadows);
    glBindTextureUnit(unit_maps_2d, maps_2d_.id());
    glBindTextureUnit(unit_maps_cube, maps_cube_.id());
}

} // namespace orrery::render::detail
