#include <orrery/render/renderer.hpp>

#include <glad/gl.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <memory>
#include <string>

#include <fmt/format.h>

#include <orrery/render/buffer.hpp>
#include <orrery/render/culling.hpp>
#include <orrery/render/lod.hpp>
#include <orrery/render/mesh.hpp>
#include <orrery/render/shader.hpp>
#include <orrery/render/texture_array.hpp>

#include "embedded_shaders.hpp"
#include "renderer_impl.hpp"

namespace orrery::render {

using namespace detail; // renderer_impl.hpp's shared types and constants

const ShaderLibrary& render_shaders() {
    return detail::render_shader_library();
}

namespace {

// Texture units and buffer binding points fixed by the shaders' layout(binding = N).
constexpr unsigned unit_materials = 1;
constexpr unsigned unit_textures = 2;
constexpr unsigned unit_emissive_textures = 6; // mesh.frag's u_EmissiveTextures
constexpr unsigned binding_lights = 0;
void add_instance_attributes(unsigned vao) {
    for (unsigned c = 0; c < 4; ++c) {
        glEnableVertexArrayAttrib(vao, attribute_world + c);
        glVertexArrayAttribFormat(vao, attribute_world + c, 4, GL_FLOAT, GL_FALSE,
                                  static_cast<GLuint>(offsetof(Instance, world) + c * 16));
        glVertexArrayAttribBinding(vao, attribute_world + c, instance_binding);
    }
    for (unsigned c = 0; c < 3; ++c) {
        glEnableVertexArrayAttrib(vao, attribute_normal_matrix + c);
        glVertexArrayAttribFormat(vao, attribute_normal_matrix + c, 3, GL_FLOAT, GL_FALSE,
                                  static_cast<GLuint>(offsetof(Instance, normal_matrix) + c * 12));
        glVertexArrayAttribBinding(vao, attribute_normal_matrix + c, instance_binding);
    }
    glEnableVertexArrayAttrib(vao, attribute_object);
    glVertexArrayAttribIFormat(vao, attribute_object, 1, GL_INT, offsetof(Instance, object));
    glVertexArrayAttribBinding(vao, attribute_object, instance_binding);
    glVertexArrayBindingDivisor(vao, instance_binding, 1);
}

} // namespace

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(const RendererOptions& options) {
    if (options.texture_size < 1 || options.texture_size > max_texture_size) {
        throw PreconditionError(
            fmt::format("render::Renderer::create(): expected texture_size in [1, {}], got {}",
                        max_texture_size, options.texture_size));
    }
    if (options.lod_levels < 0 || options.lod_levels >= impostor_level) {
        throw PreconditionError(
            fmt::format("render::Renderer::create(): expected lod_levels in [0, 6], got {}",
                        options.lod_levels));
    }
    auto impl = std::make_unique<Impl>();
    impl->options = options;
    impl->textures = detail::TextureSet(options.texture_size);
    // Every program at its first use: the lit one's variant depends on the frame's lights
    // (program()). A broken shader fails the first render(); test_gl_resources.cpp compiles
    // every variant.
    Result<detail::SkyPass> sky = detail::SkyPass::create();
    if (!sky) {
        return sky.error();
    }
    impl->sky = std::move(*sky);
    Result<detail::ShadowPass> shadows = detail::ShadowPass::create(options);
    if (!shadows) {
        return shadows.error();
    }
    impl->shadows = std::move(*shadows);
    impl->instances = Buffer::create("object instances");
    impl->shadow_instances = Buffer::create("shadow casters");
    impl->materials = TextureBuffer::create("object materials");
    impl->lights = Buffer::create("lights");
    impl->lights.set_data(std::as_bytes(std::span(&impl->light_block, 1)), true);
    impl->line_vertices = Buffer::create("line vertices");
    impl->line_vao = GlVertexArray::create("lines");
    const GLuint vao = impl->line_vao.id();
    glEnableVertexArrayAttrib(vao, 0);
    glEnableVertexArrayAttrib(vao, 1);
    glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(LineVertex, position));
    glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, offsetof(LineVertex, color));
    glVertexArrayAttribBinding(vao, 0, 0);
    glVertexArrayAttribBinding(vao, 1, 0);
    return Renderer(std::move(impl));
}

MeshId Renderer::add_mesh(const geometry::MeshData& mesh, std::string_view label) {
    impl_->meshes.push_back(upload_mesh(mesh, label));
    impl_->bounds.push_back(bounding_sphere(mesh));
    add_instance_attributes(impl_->meshes.back().vertex_array());
    Impl::Lods& lods = impl_->lods.emplace_back();
    const glm::vec3 center = impl_->bounds.back().center;
    lods.inner.push_back({center, inner_radius(mesh, center)});
    if (impl_->options.lod_levels > 0 &&
        mesh.triangle_count() <= impl_->options.lod_max_triangles) {
        for (LodLevel& level :
             lod_chain(mesh, LodChainOptions{.max_levels = impl_->options.lod_levels})) {
            lods.meshes.push_back(
                upload_mesh(level.mesh, fmt::format("{} LOD {}", label, lods.meshes.size() + 1)));
            add_instance_attributes(lods.meshes.back().vertex_array());
            lods.errors.push_back(level.error);
            lods.inner.push_back({center, inner_radius(level.mesh, center)});
        }
    }
    if (const std::optional<VolumeSphere> sphere =
            impl_->options.lod_levels > 0 ? volume_sphere(mesh) : std::nullopt) {
        geometry::MeshData point;
        point.positions = {sphere->center};
        point.normals = {glm::vec3(0.0f, 0.0f, 1.0f)};
        point.uvs = {glm::vec2(sphere->radius, 0.0f)};
        point.indices = {0, 0, 0}; // drawn as one point: the first index
        lods.impostor = upload_mesh(point, fmt::format("{} impostor", label));
        // An impostor is drawn as its solid sphere: a light inside it lights none of it.
        lods.impostor_inner = {sphere->center, sphere->radius};
        const BoundingSphere& bound = impl_->bounds.back();
        lods.impostor_reach = {
            bound.center,
            std::max(bound.radius, glm::distance(sphere->center, bound.center) + sphere->radius)};
        add_instance_attributes(lods.impostor->vertex_array());
    }
    return static_cast<MeshId>(impl_->meshes.size() - 1);
}

std::size_t Renderer::mesh_count() const noexcept {
    return impl_->meshes.size();
}

int Renderer::add_texture(const Image& image, std::string_view /*label*/) {
    if (image.width < 1 || image.height < 1 || image.width > max_texture_size ||
        image.height > max_texture_size) {
        throw PreconditionError(fmt::format("render::Renderer::add_texture(): expected an image of "
                                            "1 to {} pixels a side, got {}x{}",
                                            max_texture_size, image.width, image.height));
    }
    if (impl_->textures.size() >= max_texture_layers) {
        throw PreconditionError(fmt::format(
            "render::Renderer::add_texture(): expected at most {} textures", max_texture_layers));
    }
    return impl_->textures.add(image);
}

void Renderer::set_sky(std::span<const Image> images) {
    impl_->sky.set_images(images);
}

bool Renderer::has_sky() const noexcept {
    return impl_->sky.has_sky();
}

int Renderer::texture_count() const noexcept {
    return impl_->textures.size();
}

const RenderStats& Renderer::stats() const noexcept {
    return impl_->stats;
}

void Renderer::set_pass_timer(PassTimer* timer) noexcept {
    impl_->timer = timer;
}

// The steps of one frame, in the order render() runs them.

Status Renderer::Impl::validate(const FrameInput& frame) const {
    const auto too_many = [](std::string_view kind, std::size_t n) {
        return Error{
            "", 0,
            fmt::format("{} {} lights exceed the limit of {}", n, kind, max_lights_per_kind)};
    };
    if (frame.point_lights.size() > max_lights_per_kind) {
        return too_many("point", frame.point_lights.size());
    }
    if (frame.directional_lights.size() > max_lights_per_kind) {
        return too_many("directional", frame.directional_lights.size());
    }
    if (frame.spot_lights.size() > max_lights_per_kind) {
        return too_many("spot", frame.spot_lights.size());
    }
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const DrawItem& draw = frame.draws[i];
        if (draw.mesh >= meshes.size()) {
            return Error{"", 0,
                         fmt::format("draw {} names mesh {} but {} are loaded", i, draw.mesh,
                                     meshes.size())};
        }
        for (const int layer : {draw.material.texture_layer, draw.material.emissive_layer}) {
            if (layer < -1 || layer >= textures.size()) {
                return Error{"", 0,
                             fmt::format("draw {} names texture layer {} but {} are loaded", i,
                                         layer, textures.size())};
            }
        }
    }
    int maps_2d = 0;
    int maps_cube = 0;
    detail::ShadowPass::count(frame, ViewOptions{}, maps_2d, maps_cube);
    if (maps_2d > max_shadow_maps) {
        return Error{"", 0,
                     fmt::format("{} directional and spot lights cast shadows, more than the limit "
                                 "of {}",
                                 maps_2d, max_shadow_maps)};
    }
    if (maps_cube > max_shadow_maps) {
        return Error{"", 0,
                     fmt::format("{} point lights cast shadows, more than the limit of {}",
                                 maps_cube, max_shadow_maps)};
    }
    for (const SpotLight& spot : frame.spot_lights) {
        if (!(spot.inner_cutoff >= 0.0f && spot.inner_cutoff <= spot.outer_cutoff &&
              spot.outer_cutoff <= 90.0f)) {
            throw PreconditionError(
                fmt::format("render::Renderer::render(): expected 0 <= inner_cutoff <= "
                            "outer_cutoff <= 90, got {} and {}",
                            spot.inner_cutoff, spot.outer_cutoff));
        }
    }
    return Ok{};
}

void Renderer::Impl::begin_target(const FrameInput& frame, const RenderTarget& target,
                                  bool sky_copied) const {
    target.bind();
    target.clear(frame.clear_color, !sky_copied);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
    glEnable(GL_PROGRAM_POINT_SIZE); // impostors size their points
}

template <class DrawRun>
void Renderer::Impl::for_each_run(const FrameInput& frame, DrawRun&& draw_run) const {
    const std::size_t count = order.size();
    std::size_t begin = 0;
    while (begin < count) {
        const std::uint64_t key = run_keys[order[begin]];
        std::size_t end = begin + 1;
        while (end < count && run_keys[order[end]] == key) {
            ++end;
        }
        const MeshId mesh = frame.draws[order[begin]].mesh;
        const int level = static_cast<int>((key >> 60) & 7u);
        const GpuMesh& gpu = level_mesh(mesh, level);
        glVertexArrayVertexBuffer(gpu.vertex_array(), instance_binding, instances.id(), 0,
                                  sizeof(Instance));
        // A mirroring world matrix turns counter-clockwise triangles clockwise on screen: their
        // front faces are the clockwise ones, or the back-face culling would show the inside.
        glFrontFace(((key >> 59) & 1u) != 0 ? GL_CW : GL_CCW);
        draw_run(gpu, static_cast<int>(key & 0x0FFFFFFFu), begin, end, level == impostor_level);
        begin = end;
    }
    glFrontFace(GL_CCW);
}

Status Renderer::Impl::draw_meshes(const FrameInput& frame, const ViewOptions& view,
                                   MeshPass pass) {
    const bool explode = view.explode != 0.0f || view.force_geometry_stage;
    const bool course_look = view.look == Look::Course;
    const int features =
        (shadows.active() ? lit_shadows : 0) | (emissive_textures ? lit_emissive_textures : 0);
    const ProgramKind kind =
        view.wireframe ? (explode ? ProgramKind::UnlitExplode : ProgramKind::Unlit)
        : course_look  ? (explode ? ProgramKind::CourseExplode : ProgramKind::Course)
        : explode      ? ProgramKind::LitExplode
                       : lit_kind(features);
    // Impostor runs (only lit, never exploded: select_levels()) draw with the impostor variant.
    const ProgramKind impostor_kind = lit_kind(features | lit_impostor);
    const auto use = [&](ProgramKind k) -> Status {
        const Result<const Program*> compiled = use_with_camera(k, frame.camera);
        if (!compiled) {
            return compiled.error();
        }
        const Program& p = **compiled;
        if (k == impostor_kind) {
            p.set("u_PointScale", point_scale);
        }
        if (explode) {
            p.set("u_Explode", view.explode);
        }
        if (view.wireframe) {
            p.set("u_UnlitColor", view.wireframe_color);
        }
        p.set("u_Highlight", view.highlight >= 0 ? static_cast<unsigned>(view.highlight) + 1u : 0u);
        p.set("u_HighlightColor", view.highlight_color);
        p.set("u_HighlightStrength", view.highlight_strength);
        return Ok{};
    };
    if (Status used = use(kind); !used) {
        return used;
    }
    if (view.wireframe) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    }
    materials.bind(unit_materials);
    lights.bind_uniform(binding_lights);
    shadows.bind();
    bool blending = false;
    bool points = false; // the impostor program is in use
    Status status = Ok{};
    for_each_run(frame, [&](const GpuMesh& mesh, int group, std::size_t begin, std::size_t end,
                            bool impostor) {
        if (!status || blended(frame.draws[order[begin]]) != (pass == MeshPass::Blended)) {
            return;
        }
        if (impostor != points) {
            points = impostor;
            if (status = use(points ? impostor_kind : kind); !status) {
                return;
            }
        }
        if (!blending && !view.wireframe && pass == MeshPass::Blended) {
            // The blended runs, after the opaque ones and the sky: source-over onto what those
            // drew, keeping the target's alpha, depth tested but not written.
            blending = true;
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
            glDepthMask(GL_FALSE);
        }
        // The base colour in the look's encoding; emissive textures are always sRGB (the course
        // look does not sample them).
        textures
            .array(group & texture_group_mask,
                   course_look ? TexelEncoding::Raw : TexelEncoding::Srgb)
            .bind(unit_textures);
        textures.array(group >> texture_group_bits).bind(unit_emissive_textures);
        glBindVertexArray(mesh.vertex_array());
        const GLenum mode = impostor ? GL_POINTS : GL_TRIANGLES;
        const auto indices = static_cast<GLsizei>(impostor ? 1 : mesh.index_count());
        if (!impostor) {
            stats.triangles += (end - begin) * mesh.index_count() / 3;
        }
        if (view.instancing) {
            glDrawElementsInstancedBaseInstance(mode, indices, GL_UNSIGNED_INT, nullptr,
                                                static_cast<GLsizei>(end - begin),
                                                static_cast<GLuint>(begin));
            ++stats.mesh_draw_calls;
        } else {
            for (std::size_t i = begin; i < end; ++i) {
                glDrawElementsInstancedBaseInstance(mode, indices, GL_UNSIGNED_INT, nullptr, 1,
                                                    static_cast<GLuint>(i));
                ++stats.mesh_draw_calls;
            }
        }
    });
    if (blending) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    if (view.wireframe) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    return status;
}

Status Renderer::Impl::draw_normals(const FrameInput& frame, const ViewOptions& view) {
    if (!view.normals || order.empty()) {
        return Ok{};
    }
    const Result<const Program*> compiled = use_with_camera(ProgramKind::Normals, frame.camera);
    if (!compiled) {
        return compiled.error();
    }
    const Program& np = **compiled;
    np.set("u_Length", view.normal_length);
    np.set("u_Color", view.normal_color);
    for_each_run(frame, [&](const GpuMesh& mesh, int, std::size_t begin, std::size_t end, bool) {
        glBindVertexArray(mesh.vertex_array());
        glDrawArraysInstancedBaseInstance(GL_POINTS, 0, static_cast<GLsizei>(mesh.vertex_count()),
                                          static_cast<GLsizei>(end - begin),
                                          static_cast<GLuint>(begin));
    });
    return Ok{};
}

Status Renderer::Impl::draw_lines(const FrameInput& frame, const ViewOptions& view) {
    // Axes and paths: one vertex buffer, unlit, depth-tested.
    line_data.clear();
    if (view.axes) {
        const float a = view.axis_length;
        const glm::vec3 red{1, 0, 0}, green{0, 1, 0}, blue{0, 0, 1};
        line_data.insert(line_data.end(), {{{-a, 0, 0}, red},
                                           {{a, 0, 0}, red},
                                           {{0, -a, 0}, green},
                                           {{0, a, 0}, green},
                                           {{0, 0, -a}, blue},
                                           {{0, 0, a}, blue}});
    }
    const std::size_t axes_vertices = line_data.size();
    if (view.paths) {
        for (const Path& path : frame.paths) {
            for (const glm::vec3& p : path.points) {
                line_data.push_back({p, path.color});
            }
        }
    }
    if (line_data.empty()) {
        return Ok{};
    }
    const Result<const Program*> compiled = program(ProgramKind::Lines);
    if (!compiled) {
        return compiled.error();
    }
    const Program& lines = **compiled;
    line_vertices.write(std::as_bytes(std::span(line_data)));
    glVertexArrayVertexBuffer(line_vao.id(), 0, line_vertices.id(), 0, sizeof(LineVertex));
    glBindVertexArray(line_vao.id());
    lines.use();
    lines.set("u_ViewProjection", frame.camera.projection * frame.camera.view);
    if (axes_vertices > 0) {
        glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(axes_vertices));
    }
    GLint first = static_cast<GLint>(axes_vertices);
    if (view.paths) {
        for (const Path& path : frame.paths) {
            const auto n = static_cast<GLsizei>(path.points.size());
            if (n >= 2) {
                glDrawArrays(path.closed ? GL_LINE_LOOP : GL_LINE_STRIP, first, n);
            }
            first += n;
        }
    }
    return Ok{};
}

Status Renderer::render(const FrameInput& frame, const ViewOptions& view,
                        const RenderTarget& target) {
    Impl& r = *impl_;
    if (!(view.lod_error_pixels > 0.0f)) {
        throw PreconditionError(
            fmt::format("render::Renderer::render(): expected lod_error_pixels > 0, got {}",
                        view.lod_error_pixels));
    }
    if (Status valid = r.validate(frame); !valid) {
        return valid;
    }
    r.textures.build();
    if (view.look == Look::Course) {
        r.textures.build(TexelEncoding::Raw); // the course look samples the file's values
    }
    r.stats = RenderStats{.objects = frame.draws.size()};
    // Wireframes are unlit, and the course look lights as fixed-function GL did, without
    // shadows: neither samples a shadow map, so neither draws one.
    ViewOptions shadow_view = view;
    shadow_view.shadows = view.shadows && !view.wireframe && view.look != Look::Course;
    r.compute_spheres(frame);
    r.select_levels(frame, view, target.width(), target.height());
    // The camera's pass culls against the camera's frustum, the shadow pass against each map's
    // (pack_shadow_casters()): a caster outside the view still casts into it.
    r.pack_objects(frame, view);
    r.pack_lights(frame);
    r.draw_shadow_maps(frame, shadow_view);
    // A still camera's sky is copied into the target before the meshes (SkyPass::prepare()),
    // else drawn behind them after the opaque ones.
    const bool sky_copied = view.sky && r.sky.prepare(frame.camera, target);
    r.stats.sky_cached = sky_copied;
    r.begin_target(frame, target, sky_copied);
    // The query starts after every upload and the target's binding: llvmpipe loses a
    // time-elapsed query's start when the GL flushes its work in between (a texture upload, a
    // new framebuffer), and would report the time since boot.
    if (r.timer != nullptr) {
        r.timer->begin(Pass::Scene);
    }
    if (sky_copied) {
        r.sky.copy_into(target);
    }
    Status drawn = r.draw_meshes(frame, view, MeshPass::Opaque);
    // Later passes write colour only: the object ids stay the meshes'.
    const bool has_ids = target.color_count() > 1;
    const GLenum color_only[] = {GL_COLOR_ATTACHMENT0};
    const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    if (has_ids) {
        glNamedFramebufferDrawBuffers(target.framebuffer(), 1, color_only);
    }
    if (drawn && view.sky && !sky_copied) {
        r.sky.draw_behind(target.width(), target.height());
    }
    // The blended draws after the sky, which would otherwise cover them where no opaque draw
    // wrote depth (blended draws write none); they write object ids as the opaque ones do.
    if (drawn && r.has_blended()) {
        if (has_ids) {
            glNamedFramebufferDrawBuffers(target.framebuffer(), 2, both);
        }
        drawn = r.draw_meshes(frame, view, MeshPass::Blended);
        if (has_ids) {
            glNamedFramebufferDrawBuffers(target.framebuffer(), 1, color_only);
        }
    }
    if (drawn) {
        drawn = r.draw_normals(frame, view);
    }
    if (drawn) {
        drawn = r.draw_lines(frame, view);
    }
    if (has_ids) {
        glNamedFramebufferDrawBuffers(target.framebuffer(), 2, both);
    }
    if (r.timer != nullptr) {
        r.timer->end(Pass::Scene);
    }
    glBindVertexArray(0);
    return drawn;
}

} // namespace orrery::render
