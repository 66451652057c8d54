#include <orrery/render/renderer.hpp>

#include <glad/gl.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>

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
    return "MAX_LIGHTS " + std::to_string(max_lights_per_kind);
}

} // namespace

struct Renderer::Impl {
    RendererOptions options;
    std::vector<GpuMesh> meshes;

    std::vector<Image> textures; // resized to options.texture_size, kept to rebuild the array
    std::unordered_map<std::string, int> texture_by_path;
    TextureArray texture_array;
    bool textures_dirty = true;

    Program lit, lit_explode, unlit, unlit_explode, normals, lines;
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
        throw PreconditionError("render::Renderer::create(): expected a power-of-two "
                                "texture_size, got " +
                                std::to_string(options.texture_size));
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

Result<int> Renderer::add_texture(const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::path key = std::filesystem::weakly_canonical(path, ec);
    if (ec) {
        key = path;
    }
    const auto found = impl_->texture_by_path.find(key.string());
    if (found != impl_->texture_by_path.end()) {
        return found->second;
    }
    Result<Image> image = decode_texture_file(path);
    if (!image) {
        return image.error();
    }
    const int layer = add_texture(*image, path.filename().string());
    impl_->texture_by_path.emplace(key.string(), layer);
    return layer;
}

int Renderer::add_texture(const Image& image, std::string_view /*label*/) {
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

Status Renderer::render(const FrameInput& frame, const ViewOptions& view,
                        const RenderTarget& target) {
    Impl& r = *impl_;
    const auto too_many = [](std::string_view kind, std::size_t n) {
        return Error{"", 0,
                     std::to_string(n) + " " + std::string(kind) + " lights exceed the limit of " +
                         std::to_string(max_lights_per_kind)};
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
        if (draw.mesh >= r.meshes.size()) {
            return Error{"", 0,
                         "draw " + std::to_string(i) + " names mesh " + std::to_string(draw.mesh) +
                             " but " + std::to_string(r.meshes.size()) + " are loaded"};
        }
        if (draw.material.texture_layer < -1 ||
            draw.material.texture_layer >= static_cast<int>(r.textures.size())) {
            return Error{"", 0,
                         "draw " + std::to_string(i) + " names texture layer " +
                             std::to_string(draw.material.texture_layer) + " but " +
                             std::to_string(r.textures.size()) + " are loaded"};
        }
    }
    for (const SpotLight& spot : frame.spot_lights) {
        if (!(spot.inner_cutoff >= 0.0f && spot.inner_cutoff <= spot.outer_cutoff &&
              spot.outer_cutoff <= 90.0f)) {
            throw PreconditionError("render::Renderer::render(): expected 0 <= inner_cutoff <= "
                                    "outer_cutoff <= 90, got " +
                                    std::to_string(spot.inner_cutoff) + " and " +
                                    std::to_string(spot.outer_cutoff));
        }
    }
    if (r.textures_dirty) {
        r.rebuild_texture_array();
    }

    const glm::mat4& view_matrix = frame.camera.view;
    const glm::mat3 view3(view_matrix);

    // Objects sorted by mesh (stable: equal meshes keep submission order), so each mesh is one
    // contiguous run of per-object texels: one instanced draw per run.
    const std::size_t count = frame.draws.size();
    r.order.resize(count);
    std::iota(r.order.begin(), r.order.end(), 0u);
    std::stable_sort(r.order.begin(), r.order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return frame.draws[a].mesh < frame.draws[b].mesh;
    });
    r.transform_data.resize(count * transform_texels);
    r.material_data.resize(count * material_texels);
    for (std::size_t slot = 0; slot < count; ++slot) {
        const DrawItem& draw = frame.draws[r.order[slot]];
        glm::vec4* t = &r.transform_data[slot * transform_texels];
        for (int c = 0; c < 4; ++c) {
            t[c] = draw.world[c];
        }
        const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(view_matrix * draw.world));
        for (int c = 0; c < 3; ++c) {
            t[4 + c] = glm::vec4(normal_matrix[c], 0.0f);
        }
        const Material& m = draw.material;
        glm::vec4* mt = &r.material_data[slot * material_texels];
        mt[0] = rgb(m.diffuse, m.shininess);
        mt[1] = rgb(m.ambient, static_cast<float>(m.texture_layer));
        mt[2] = rgb(m.specular);
        mt[3] = rgb(m.emissive);
    }
    if (count > 0) {
        r.transforms.update(r.transform_data);
        r.materials.update(r.material_data);
    }

    // Lights to view space once per frame.
    LightBlock& lb = r.light_block;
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
    r.lights.write(std::as_bytes(std::span(&lb, 1)));

    target.bind();
    target.clear(frame.clear_color);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_BLEND);

    r.stats = RenderStats{};
    r.stats.objects = count;
    const bool explode = view.explode != 0.0f || view.force_geometry_stage;
    const Program& program =
        view.wireframe ? (explode ? r.unlit_explode : r.unlit) : (explode ? r.lit_explode : r.lit);
    program.use();
    program.set("u_View", view_matrix);
    program.set("u_Projection", frame.camera.projection);
    if (explode) {
        program.set("u_Explode", view.explode);
    }
    if (view.wireframe) {
        program.set("u_UnlitColor", view.wireframe_color);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    }
    r.transforms.bind(unit_transforms);
    r.materials.bind(unit_materials);
    r.texture_array.bind(unit_textures);
    r.lights.bind_uniform(binding_lights);
    const int base_location = program.uniform_location("u_ObjectBase");

    // Runs of equal meshes in the sorted order.
    const auto for_each_run = [&](auto&& draw_run) {
        std::size_t begin = 0;
        while (begin < count) {
            const MeshId mesh = frame.draws[r.order[begin]].mesh;
            std::size_t end = begin + 1;
            while (end < count && frame.draws[r.order[end]].mesh == mesh) {
                ++end;
            }
            draw_run(r.meshes[mesh], begin, end);
            begin = end;
        }
    };
    for_each_run([&](const GpuMesh& mesh, std::size_t begin, std::size_t end) {
        glBindVertexArray(mesh.vertex_array());
        const auto indices = static_cast<GLsizei>(mesh.index_count());
        r.stats.triangles += (end - begin) * mesh.index_count() / 3;
        if (view.instancing) {
            glProgramUniform1i(program.id(), base_location, static_cast<GLint>(begin));
            glDrawElementsInstanced(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr,
                                    static_cast<GLsizei>(end - begin));
            ++r.stats.mesh_draw_calls;
        } else {
            for (std::size_t i = begin; i < end; ++i) {
                glProgramUniform1i(program.id(), base_location, static_cast<GLint>(i));
                glDrawElements(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr);
                ++r.stats.mesh_draw_calls;
            }
        }
    });
    if (view.wireframe) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }

    if (view.normals && count > 0) {
        const Program& np = r.normals;
        np.use();
        np.set("u_View", view_matrix);
        np.set("u_Projection", frame.camera.projection);
        np.set("u_Length", view.normal_length);
        np.set("u_Color", view.normal_color);
        const int normals_base = np.uniform_location("u_ObjectBase");
        for_each_run([&](const GpuMesh& mesh, std::size_t begin, std::size_t end) {
            glBindVertexArray(mesh.vertex_array());
            glProgramUniform1i(np.id(), normals_base, static_cast<GLint>(begin));
            glDrawArraysInstanced(GL_POINTS, 0, static_cast<GLsizei>(mesh.vertex_count()),
                                  static_cast<GLsizei>(end - begin));
        });
    }

    // Axes and paths: one vertex buffer, unlit, depth-tested.
    r.line_data.clear();
    if (view.axes) {
        const float a = view.axis_length;
        const glm::vec3 red{1, 0, 0}, green{0, 1, 0}, blue{0, 0, 1};
        r.line_data.insert(r.line_data.end(), {{{-a, 0, 0}, red},
                                               {{a, 0, 0}, red},
                                               {{0, -a, 0}, green},
                                               {{0, a, 0}, green},
                                               {{0, 0, -a}, blue},
                                               {{0, 0, a}, blue}});
    }
    const std::size_t axes_vertices = r.line_data.size();
    if (view.paths) {
        for (const Path& path : frame.paths) {
            for (const glm::vec3& p : path.points) {
                r.line_data.push_back({p, path.color});
            }
        }
    }
    if (!r.line_data.empty()) {
        r.line_vertices.write(std::as_bytes(std::span(r.line_data)));
        glVertexArrayVertexBuffer(r.line_vao.id(), 0, r.line_vertices.id(), 0, sizeof(LineVertex));
        glBindVertexArray(r.line_vao.id());
        r.lines.use();
        r.lines.set("u_ViewProjection", frame.camera.projection * view_matrix);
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
    glBindVertexArray(0);
    return Ok{};
}

// ---- SrgbResolve ----

struct SrgbResolve::Impl {
    Program program;
    GlVertexArray empty_vao;
    float gamma = 0.0f;
};

SrgbResolve::SrgbResolve(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SrgbResolve::SrgbResolve(SrgbResolve&&) noexcept = default;
SrgbResolve& SrgbResolve::operator=(SrgbResolve&&) noexcept = default;
SrgbResolve::~SrgbResolve() = default;

Result<SrgbResolve> SrgbResolve::create(float gamma) {
    auto impl = std::make_unique<Impl>();
    Result<Program> program =
        Program::compile(render_shaders(), {"fullscreen.vert", "resolve.frag"}, {}, "resolve");
    if (!program) {
        return program.error();
    }
    impl->program = std::move(program).value();
    impl->empty_vao = GlVertexArray::create("fullscreen triangle");
    impl->gamma = gamma;
    return SrgbResolve(std::move(impl));
}

Status SrgbResolve::resolve(const RenderTarget& scene, unsigned destination, int width,
                            int height) {
    if (width != scene.width() || height != scene.height()) {
        throw PreconditionError("render::SrgbResolve::resolve(): scene is " +
                                std::to_string(scene.width()) + "x" +
                                std::to_string(scene.height()) + ", destination " +
                                std::to_string(width) + "x" + std::to_string(height));
    }
    glBindFramebuffer(GL_FRAMEBUFFER, destination);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glBindTextureUnit(0, scene.color_texture(0));
    impl_->program.use();
    impl_->program.set("u_Gamma", impl_->gamma);
    glBindVertexArray(impl_->empty_vao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    return Ok{};
}

} // namespace orrery::render
