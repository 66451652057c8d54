#include <orrery/render/renderer.hpp>

#include <glad/gl.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <fmt/format.h>

#include <orrery/render/buffer.hpp>
#include <orrery/render/mesh.hpp>
#include <orrery/render/shader.hpp>
#include <orrery/render/texture_array.hpp>

#include "embedded_shaders.hpp"

namespace orrery::render {

const ShaderLibrary& render_shaders() {
    return detail::render_shader_library();
}

namespace {

// Texture units and buffer binding points fixed by the shaders' layout(binding = N).
constexpr unsigned unit_transforms = 0;
constexpr unsigned unit_materials = 1;
constexpr unsigned unit_textures = 2;
constexpr unsigned binding_lights = 0;

constexpr std::size_t transform_texels = 7; // world matrix (4) + view-space normal matrix (3)
constexpr std::size_t material_texels = 4;

// std140 mirror of the `Lights` block in mesh.frag: every member is a vec4 (16 bytes), arrays of
// vec4-only structs have no extra padding.
struct PointLightStd140 {
    glm::vec4 position, ambient, diffuse, specular, attenuation;
};
struct DirectionalLightStd140 {
    glm::vec4 direction, ambient, diffuse, specular;
};
struct SpotLightStd140 {
    glm::vec4 position, direction, ambient, diffuse, specular, attenuation, cutoff;
};
struct LightBlock {
    glm::ivec4 counts{0};
    glm::vec4 global_ambient{0.0f};
    PointLightStd140 points[max_lights_per_kind];
    DirectionalLightStd140 directionals[max_lights_per_kind];
    SpotLightStd140 spots[max_lights_per_kind];
};
static_assert(sizeof(PointLightStd140) == 80 && sizeof(SpotLightStd140) == 112);
static_assert(sizeof(LightBlock) == 32 + 16 * (80 + 64 + 112));

struct LineVertex {
    glm::vec3 position;
    glm::vec3 color;
};

glm::vec4 rgb(glm::vec3 c, float w = 0.0f) {
    return {c, w};
}

std::string define_max_lights() {
    return fmt::format("MAX_LIGHTS {}", max_lights_per_kind);
}

} // namespace

struct Renderer::Impl {
    RendererOptions options;
    std::vector<GpuMesh> meshes;

    std::vector<Image> textures; // resized to options.texture_size, kept to rebuild the array
    TextureArray texture_array;
    bool textures_dirty = true;

    Program lit, lit_explode, course, course_explode, unlit, unlit_explode, normals, lines;
    TextureBuffer transforms, materials;
    Buffer lights;
    Buffer line_vertices;
    GlVertexArray line_vao;

    // Reused every frame so steady-state rendering does not allocate.
    std::vector<std::uint32_t> order;
    std::vector<glm::vec4> transform_data, material_data;
    std::vector<LineVertex> line_data;
    LightBlock light_block{};
    RenderStats stats;

    [[nodiscard]] Status validate(const FrameInput& frame) const;
    void pack_objects(const FrameInput& frame);
    void pack_lights(const FrameInput& frame);
    void begin_target(const FrameInput& frame, const RenderTarget& target) const;
    template <class DrawRun>
    void for_each_run(const FrameInput& frame, DrawRun&& draw_run) const;
    void draw_meshes(const FrameInput& frame, const ViewOptions& view);
    void draw_normals(const FrameInput& frame, const ViewOptions& view);
    void draw_lines(const FrameInput& frame, const ViewOptions& view);

    void rebuild_texture_array() {
        const int size = options.texture_size;
        const int layers = std::max<int>(1, static_cast<int>(textures.size()));
        texture_array = TextureArray::create(size, size, layers, "scene textures");
        if (textures.empty()) {
            Image white(1, 1);
            white.set(0, 0, {255, 255, 255, 255});
            texture_array.upload(0, white);
        }
        for (std::size_t i = 0; i < textures.size(); ++i) {
            texture_array.upload(static_cast<int>(i), textures[i]);
        }
        textures_dirty = false;
    }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(const RendererOptions& options) {
    if (options.texture_size < 1 || (options.texture_size & (options.texture_size - 1)) != 0) {
        throw PreconditionError(
            fmt::format("render::Renderer::create(): expected a power-of-two texture_size, got {}",
                        options.texture_size));
    }
    auto impl = std::make_unique<Impl>();
    impl->options = options;
    const ShaderLibrary& library = render_shaders();
    const std::string max_lights = define_max_lights();
    struct Variant {
        Program* program;
        std::vector<std::string_view> files;
        std::vector<std::string> defines;
        std::string_view label;
    };
    const Variant variants[] = {
        {&impl->lit, {"mesh.vert", "mesh.frag"}, {max_lights}, "mesh (lit)"},
        {&impl->lit_explode,
         {"mesh.vert", "mesh.geom", "mesh.frag"},
         {max_lights},
         "mesh (lit, explode)"},
        {&impl->course, {"course.vert", "course.frag"}, {max_lights}, "mesh (course look)"},
        {&impl->course_explode,
         {"course.vert", "course.geom", "course.frag"},
         {max_lights},
         "mesh (course look, explode)"},
        {&impl->unlit, {"mesh.vert", "mesh.frag"}, {"UNLIT"}, "mesh (unlit)"},
        {&impl->unlit_explode,
         {"mesh.vert", "mesh.geom", "mesh.frag"},
         {"UNLIT"},
         "mesh (unlit, explode)"},
        {&impl->normals, {"normals.vert", "normals.geom", "color.frag"}, {}, "normals"},
        {&impl->lines, {"lines.vert", "lines.frag"}, {}, "lines"},
    };
    for (const Variant& variant : variants) {
        Result<Program> program =
            Program::compile(library, variant.files, variant.defines, variant.label);
        if (!program) {
            return program.error();
        }
        *variant.program = std::move(program).value();
    }
    impl->transforms = TextureBuffer::create("object transforms");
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
    if (impl_->textures.size() >= static_cast<std::size_t>(max_texture_layers)) {
        throw PreconditionError(fmt::format(
            "render::Renderer::add_texture(): expected at most {} textures", max_texture_layers));
    }
    const int size = impl_->options.texture_size;
    impl_->textures.push_back(resize_srgb(image, size, size));
    impl_->textures_dirty = true;
    return static_cast<int>(impl_->textures.size() - 1);
}

int Renderer::texture_count() const noexcept {
    return static_cast<int>(impl_->textures.size());
}

const RenderStats& Renderer::stats() const noexcept {
    return impl_->stats;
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
        if (draw.material.texture_layer < -1 ||
            draw.material.texture_layer >= static_cast<int>(textures.size())) {
            return Error{"", 0,
                         fmt::format("draw {} names texture layer {} but {} are loaded", i,
                                     draw.material.texture_layer, textures.size())};
        }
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

void Renderer::Impl::pack_objects(const FrameInput& frame) {
    const glm::mat4& view_matrix = frame.camera.view;
    // Objects sorted by mesh (stable: equal meshes keep submission order), so each mesh is one
    // contiguous run of per-object texels: one instanced draw per run.
    const std::size_t count = frame.draws.size();
    order.resize(count);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return frame.draws[a].mesh < frame.draws[b].mesh;
    });
    transform_data.resize(count * transform_texels);
    material_data.resize(count * material_texels);
    for (std::size_t slot = 0; slot < count; ++slot) {
        const DrawItem& draw = frame.draws[order[slot]];
        glm::vec4* t = &transform_data[slot * transform_texels];
        for (int c = 0; c < 4; ++c) {
            t[c] = draw.world[c];
        }
        const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(view_matrix * draw.world));
        for (int c = 0; c < 3; ++c) {
            t[4 + c] = glm::vec4(normal_matrix[c], 0.0f);
        }
        const Material& m = draw.material;
        glm::vec4* mt = &material_data[slot * material_texels];
        mt[0] = rgb(m.diffuse, m.shininess);
        mt[1] = rgb(m.ambient, static_cast<float>(m.texture_layer));
        mt[2] = rgb(m.specular);
        mt[3] = rgb(m.emissive);
    }
    if (count > 0) {
        transforms.update(transform_data);
        materials.update(material_data);
    }
}

void Renderer::Impl::pack_lights(const FrameInput& frame) {
    // Lights go to view space once per frame, not once per fragment.
    const glm::mat4& view_matrix = frame.camera.view;
    const glm::mat3 view3(view_matrix);
    LightBlock& lb = light_block;
    lb.counts = glm::ivec4(static_cast<int>(frame.point_lights.size()),
                           static_cast<int>(frame.directional_lights.size()),
                           static_cast<int>(frame.spot_lights.size()), 0);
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

void Renderer::Impl::begin_target(const FrameInput& frame, const RenderTarget& target) const {
    target.bind();
    target.clear(frame.clear_color);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);
}

template <class DrawRun>
void Renderer::Impl::for_each_run(const FrameInput& frame, DrawRun&& draw_run) const {
    const std::size_t count = frame.draws.size();
    std::size_t begin = 0;
    while (begin < count) {
        const MeshId mesh = frame.draws[order[begin]].mesh;
        std::size_t end = begin + 1;
        while (end < count && frame.draws[order[end]].mesh == mesh) {
            ++end;
        }
        draw_run(meshes[mesh], begin, end);
        begin = end;
    }
}

void Renderer::Impl::draw_meshes(const FrameInput& frame, const ViewOptions& view) {
    const bool explode = view.explode != 0.0f || view.force_geometry_stage;
    const bool course_look = view.look == Look::Course;
    const Program& program = view.wireframe ? (explode ? unlit_explode : unlit)
                             : course_look  ? (explode ? course_explode : course)
                                            : (explode ? lit_explode : lit);
    program.use();
    program.set("u_View", frame.camera.view);
    program.set("u_Projection", frame.camera.projection);
    if (explode) {
        program.set("u_Explode", view.explode);
    }
    if (view.wireframe) {
        program.set("u_UnlitColor", view.wireframe_color);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    }
    transforms.bind(unit_transforms);
    materials.bind(unit_materials);
    texture_array.bind(unit_textures);
    lights.bind_uniform(binding_lights);
    const int base_location = program.uniform_location("u_ObjectBase");
    for_each_run(frame, [&](const GpuMesh& mesh, std::size_t begin, std::size_t end) {
        glBindVertexArray(mesh.vertex_array());
        const auto indices = static_cast<GLsizei>(mesh.index_count());
        stats.triangles += (end - begin) * mesh.index_count() / 3;
        if (view.instancing) {
            glProgramUniform1i(program.id(), base_location, static_cast<GLint>(begin));
            glDrawElementsInstanced(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr,
                                    static_cast<GLsizei>(end - begin));
            ++stats.mesh_draw_calls;
        } else {
            for (std::size_t i = begin; i < end; ++i) {
                glProgramUniform1i(program.id(), base_location, static_cast<GLint>(i));
                glDrawElements(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr);
                ++stats.mesh_draw_calls;
            }
        }
    });
    if (view.wireframe) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
}

void Renderer::Impl::draw_normals(const FrameInput& frame, const ViewOptions& view) {
    if (!view.normals || frame.draws.empty()) {
        return;
    }
    const Program& np = normals;
    np.use();
    np.set("u_View", frame.camera.view);
    np.set("u_Projection", frame.camera.projection);
    np.set("u_Length", view.normal_length);
    np.set("u_Color", view.normal_color);
    const int normals_base = np.uniform_location("u_ObjectBase");
    for_each_run(frame, [&](const GpuMesh& mesh, std::size_t begin, std::size_t end) {
        glBindVertexArray(mesh.vertex_array());
        glProgramUniform1i(np.id(), normals_base, static_cast<GLint>(begin));
        glDrawArraysInstanced(GL_POINTS, 0, static_cast<GLsizei>(mesh.vertex_count()),
                              static_cast<GLsizei>(end - begin));
    });
}

void Renderer::Impl::draw_lines(const FrameInput& frame, const ViewOptions& view) {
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
        return;
    }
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
}

Status Renderer::render(const FrameInput& frame, const ViewOptions& view,
                        const RenderTarget& target) {
    Impl& r = *impl_;
    if (Status valid = r.validate(frame); !valid) {
        return valid;
    }
    if (r.textures_dirty) {
        r.rebuild_texture_array();
    }
    r.pack_objects(frame);
    r.pack_lights(frame);
    r.stats = RenderStats{.objects = frame.draws.size()};
    r.begin_target(frame, target);
    r.draw_meshes(frame, view);
    r.draw_normals(frame, view);
    r.draw_lines(frame, view);
    glBindVertexArray(0);
    return Ok{};
}

} // namespace orrery::render
