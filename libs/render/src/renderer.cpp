#include <orrery/render/renderer.hpp>

#include <glad/gl.h>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include <fmt/format.h>

#include <orrery/render/buffer.hpp>
#include <orrery/render/culling.hpp>
#include <orrery/render/lod.hpp>
#include <orrery/render/mesh.hpp>
#include <orrery/render/shader.hpp>
#include <orrery/render/texture_array.hpp>

#include "embedded_shaders.hpp"
#include "shadow_pass.hpp"
#include "sky_pass.hpp"
#include "texture_set.hpp"

namespace orrery::render {

const ShaderLibrary& render_shaders() {
    return detail::render_shader_library();
}

namespace {

// Texture units and buffer binding points fixed by the shaders' layout(binding = N).
constexpr unsigned unit_materials = 1;
constexpr unsigned unit_textures = 2;
constexpr unsigned unit_emissive_textures = 6; // mesh.frag's u_EmissiveTextures
constexpr unsigned binding_lights = 0;
// A run key holds two texture-array groups (base colour, emissive) of 14 bits each.
constexpr unsigned texture_group_bits = 14;
constexpr int texture_group_mask = (1 << texture_group_bits) - 1;

constexpr std::size_t material_texels = 5; // mesh.frag's layout

// The level of detail of a sphere impostor (ViewOptions::impostor_pixels): the mesh's volume
// sphere drawn as one point. Its GPU mesh is one vertex (the sphere's centre, its radius in the
// texture coordinate u) drawn as GL_POINTS by the IMPOSTOR variant of mesh.vert and mesh.frag,
// which size the point (impostor.vert) and shade it as the sphere, and in the shadow pass by
// shadow_depth.vert (impostor.vert too) and shadow_depth.frag where u_Impostor (at this
// location) is 1.
constexpr int impostor_level = 7;
constexpr int impostor_uniform = 20;

// Per-instance vertex attributes (mesh.vert, normals.vert), one Instance per drawn object in
// slot order, read through vertex-buffer binding 1 with divisor 1: a draw of objects
// [begin, end) is one glDrawElementsInstancedBaseInstance(count = end - begin, base = begin).
// (Fetching the matrices with texelFetch from a buffer texture made llvmpipe's instanced draws
// 2.7x slower than one draw per object; attributes are fetched by its vertex loader.)
constexpr unsigned instance_binding = 1;
constexpr unsigned attribute_world = 3;         // mat4: 3, 4, 5, 6
constexpr unsigned attribute_normal_matrix = 7; // mat3: 7, 8, 9
constexpr unsigned attribute_object = 10;       // int: the slot, indexes u_Materials
struct Instance {
    glm::vec4 world[4];
    glm::vec3 normal_matrix[3];
    std::int32_t object;
};
static_assert(sizeof(Instance) == 104);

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

bool blended(const DrawItem& draw) {
    return draw.material.alpha_mode == AlphaMode::Blend;
}

glm::vec4 rgb(glm::vec3 c, float w = 0.0f) {
    return {c, w};
}

std::string define_max_lights() {
    return fmt::format("MAX_LIGHTS {}", max_lights_per_kind);
}

} // namespace

// The two mesh passes of a frame: the opaque and masked draws, then (after the sky) the blended
// ones, back to front.
enum class MeshPass { Opaque, Blended };

// The shader programs, compiled at their first use: a frame that shows no wireframe, explode,
// normals or lines compiles only the lit mesh program.
enum class ProgramKind {
    Lit, // Lit + LitFeature bits: 8 variants
    LitExplode = Lit + 8,
    Unlit,
    UnlitExplode,
    Normals,
    Lines,
    Course,
    CourseExplode,
    Count
};

// The lit mesh program's features, compiled in as variants (mesh.frag's defines) rather than
// branched on: llvmpipe runs both sides of an `if` under a mask, so an untaken shadow lookup
// still costs its taps (the demo's frame without shadows: 26 ms with the lookups' code in
// the shader, 21 ms without). Each variant is compiled at its first use.
enum LitFeature : int {
    lit_shadows = 1,           // SHADOWS: the frame has shadow maps (shadows.frag linked)
    lit_impostor = 2,          // IMPOSTOR: sphere impostors (points)
    lit_emissive_textures = 4, // EMISSIVE_TEXTURES: some drawn material has an emissive texture
};

// Whether `world` mirrors (a negative determinant: an odd number of negative scales), which
// reverses the winding of every triangle it draws.
bool mirrors(const glm::mat4& world) {
    return glm::determinant(glm::mat3(world)) < 0.0f;
}

ProgramKind lit_kind(int features) {
    return static_cast<ProgramKind>(static_cast<int>(ProgramKind::Lit) + features);
}

struct Renderer::Impl {
    RendererOptions options;
    std::vector<GpuMesh> meshes;
    std::vector<BoundingSphere> bounds; // per mesh, model space
    // Per mesh, its coarser levels (lod_chain()): GPU meshes and their errors in model units.
    struct Lods {
        std::vector<GpuMesh> meshes;
        std::vector<float> errors;
        std::optional<GpuMesh> impostor; // a mesh with a volume (volume_sphere())
        // Per level (0: the mesh itself; impostor_level: its volume sphere), model space: the
        // ball from which every triangle is seen from behind (inner_radius()); radius 0: none.
        std::vector<BoundingSphere> inner;
        BoundingSphere impostor_inner;
    };
    std::vector<Lods> lods;

    detail::TextureSet textures;

    Program programs[static_cast<int>(ProgramKind::Count)];
    // The lit variants (ProgramKind::Lit + LitFeature bits) per number of point, directional
    // and spot lights, compiled in so that mesh.frag's light loops unroll: the demo's scene pass
    // takes 19 ms with its one point light compiled in, 24 ms with the count read from the
    // block. Keyed as program() computes it.
    std::map<std::uint32_t, Program> lit_programs;
    TextureBuffer materials;
    Buffer instances;
    Buffer lights;
    Buffer line_vertices;
    GlVertexArray line_vao;
    detail::SkyPass sky;
    detail::ShadowPass shadows;

    // Reused every frame so steady-state rendering does not allocate.
    std::vector<std::uint32_t> order;     // drawn objects (culled ones left out), by run
    std::vector<std::uint64_t> run_keys;  // per draw: mesh << 32 | texture group
    std::vector<Instance> instance_data;  // per slot of `order`
    std::vector<glm::vec4> material_data; // per slot of `order`
    std::vector<float> view_depth;        // per draw: sort_blended()'s key
    std::vector<LineVertex> line_data;
    std::vector<BoundingSphere> spheres;     // per draw, world space
    std::vector<std::uint8_t> draw_mirrored; // per draw: mirrors(world), for both passes' runs
    std::vector<std::uint8_t> draw_levels;   // per draw: its LOD level, kept for the hysteresis
    LightBlock light_block{};
    // The shadow pass's casters: per depth map (ShadowPass::View), the draws whose bounding
    // sphere touches that map's frustum, as runs of one mesh over shadow_instance_data.
    struct ShadowRun {
        MeshId mesh = 0;
        int level = 0;
        bool mirrored = false; // drawn with clockwise front faces (mirrors())
        std::uint32_t begin = 0, end = 0;
        bool operator==(const ShadowRun&) const = default;
    };
    Buffer shadow_instances;
    std::vector<Instance> shadow_instance_data, previous_shadow_instance_data;
    std::vector<ShadowRun> shadow_runs, previous_shadow_runs;
    std::vector<std::uint32_t> view_runs; // per map: its first run; one past the last at the end
    std::vector<NdcRect> view_covers;     // per map: where its casters' bounding spheres land
    std::vector<detail::ShadowPass::View> previous_shadow_views;
    // One map's casters: (mesh << 3 | LOD level, draw index).
    std::vector<std::pair<std::uint64_t, std::uint32_t>> caster_keys;
    RenderStats stats;
    PassTimer* timer = nullptr;
    float point_scale = 0.0f;       // the target's pixels per clip-space unit (select_levels())
    bool emissive_textures = false; // a drawn material has one (pack_objects())
    glm::ivec3 light_counts{0};     // the frame's point, directional, spot lights (pack_lights())

    [[nodiscard]] Result<const Program*> program(ProgramKind kind);
    /// program(kind), in use, with the camera's u_View and u_Projection set.
    [[nodiscard]] Result<const Program*> use_with_camera(ProgramKind kind, const Camera& camera);
    [[nodiscard]] Status validate(const FrameInput& frame) const;
    void pack_objects(const FrameInput& frame, const ViewOptions& view);
    void sort_blended(const FrameInput& frame);
    [[nodiscard]] std::uint32_t texture_groups(const Material& m, TexelEncoding encoding) const;
    [[nodiscard]] bool has_blended() const noexcept {
        return !order.empty() && (run_keys[order.back()] >> 63) != 0;
    }
    void pack_lights(const FrameInput& frame);
    void begin_target(const FrameInput& frame, const RenderTarget& target, bool sky_copied) const;
    template <class DrawRun>
    void for_each_run(const FrameInput& frame, DrawRun&& draw_run) const;
    [[nodiscard]] Status draw_meshes(const FrameInput& frame, const ViewOptions& view,
                                     MeshPass pass);
    [[nodiscard]] Status draw_normals(const FrameInput& frame, const ViewOptions& view);
    [[nodiscard]] Status draw_lines(const FrameInput& frame, const ViewOptions& view);
    void compute_spheres(const FrameInput& frame);
    void select_levels(const FrameInput& frame, const ViewOptions& view, int width, int height);
    [[nodiscard]] const GpuMesh& level_mesh(MeshId mesh, int level) const {
        return level == 0                ? meshes[mesh]
               : level == impostor_level ? *lods[mesh].impostor
                                         : lods[mesh].meshes[static_cast<std::size_t>(level - 1)];
    }
    [[nodiscard]] const BoundingSphere& inner_ball(MeshId mesh, int level) const {
        return level == impostor_level ? lods[mesh].impostor_inner
                                       : lods[mesh].inner[static_cast<std::size_t>(level)];
    }
    // Whether the light at `light` (world) sees only the back of `draw` at `level`: it is inside
    // the draw's inner ball (in model space, through an invertible world matrix).
    [[nodiscard]] bool faces_away(const DrawItem& draw, int level, const BoundingSphere& sphere,
                                  glm::vec3 light) const;
    [[nodiscard]] detail::Bounds world_bounds(const FrameInput& frame) const;
    void pack_shadow_casters(const FrameInput& frame,
                             std::span<const detail::ShadowPass::View> maps);
    [[nodiscard]] bool shadow_casters_unchanged(std::span<const detail::ShadowPass::View> maps);
    void draw_shadow_maps(const FrameInput& frame, const ViewOptions& view);
};

Result<const Program*> Renderer::Impl::use_with_camera(ProgramKind kind, const Camera& camera) {
    const Result<const Program*> compiled = program(kind);
    if (compiled) {
        const Program& p = **compiled;
        p.use();
        p.set("u_View", camera.view);
        p.set("u_Projection", camera.projection);
    }
    return compiled;
}

Result<const Program*> Renderer::Impl::program(ProgramKind kind) {
    const int index = static_cast<int>(kind);
    const bool lit_variant = index < static_cast<int>(ProgramKind::LitExplode);
    // Light counts are at most max_lights_per_kind (16): 5 bits each above the 3 feature bits.
    const auto key = static_cast<std::uint32_t>(index | light_counts.x << 3 | light_counts.y << 8 |
                                                light_counts.z << 13);
    if (lit_variant) {
        if (const auto found = lit_programs.find(key); found != lit_programs.end()) {
            return &found->second;
        }
    } else if (Program& slot = programs[index]; slot) {
        return &slot;
    }
    struct Variant {
        std::vector<std::string_view> files;
        std::vector<std::string> defines;
        std::string_view label;
    };
    const std::string max_lights = define_max_lights();
    const Variant variants[] = {
        {{"mesh.vert", "mesh.geom", "mesh.frag", "shadows.frag"},
         {max_lights, "SHADOWS", "EMISSIVE_TEXTURES"},
         "mesh (lit, explode)"},
        {{"mesh.vert", "mesh.frag"}, {"UNLIT"}, "mesh (unlit)"},
        {{"mesh.vert", "mesh.geom", "mesh.frag"}, {"UNLIT"}, "mesh (unlit, explode)"},
        {{"normals.vert", "normals.geom", "color.frag"}, {}, "normals"},
        {{"lines.vert", "lines.frag"}, {}, "lines"},
        {{"course.vert", "course.frag"}, {max_lights}, "mesh (course look)"},
        {{"course.vert", "course.geom", "course.frag"},
         {max_lights},
         "mesh (course look, explode)"},
    };
    Variant lit;
    std::string lit_label; // lit.label's text
    if (lit_variant) {
        lit.files = {"mesh.vert", "mesh.frag"};
        lit.defines = {max_lights, fmt::format("POINT_LIGHTS {}", light_counts.x),
                       fmt::format("DIRECTIONAL_LIGHTS {}", light_counts.y),
                       fmt::format("SPOT_LIGHTS {}", light_counts.z)};
        std::string features;
        const auto feature = [&](int bit, const char* define, const char* name) {
            if ((index & bit) != 0) {
                lit.defines.emplace_back(define);
                features += fmt::format(", {}", name);
            }
        };
        feature(lit_shadows, "SHADOWS", "shadows");
        feature(lit_impostor, "IMPOSTOR", "impostors");
        feature(lit_emissive_textures, "EMISSIVE_TEXTURES", "emissive textures");
        if ((index & lit_shadows) != 0) {
            lit.files.emplace_back("shadows.frag");
        }
        if ((index & lit_impostor) != 0) {
            lit.files.emplace_back("impostor.vert");
        }
        lit_label = fmt::format("mesh (lit{}; {}, {}, {} lights)", features, light_counts.x,
                                light_counts.y, light_counts.z);
        lit.label = lit_label;
    }
    const Variant& variant =
        lit_variant ? lit : variants[index - static_cast<int>(ProgramKind::LitExplode)];
    Result<Program> compiled =
        Program::compile(render_shaders(), variant.files, variant.defines, variant.label);
    if (!compiled) {
        return compiled.error();
    }
    if (lit_variant) {
        return &lit_programs.emplace(key, std::move(compiled).value()).first->second;
    }
    programs[index] = std::move(compiled).value();
    return &programs[index];
}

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

// The blended draws, the tail of `order` (run key bit 63), back to front: by the view-space depth
// of their bounding sphere's centre, farthest first (stable: equal depths keep the submission
// order), so that source-over composes them as they are seen. Neighbours with equal run keys
// still share one instanced draw, which draws its instances in order.
// The texture arrays a draw samples, as a run key's low 32 bits: the diffuse texture's group in
// bits 0-15, the emissive texture's in bits 16-31 (0 without one; groups < max_texture_layers
// < 2^16).
// The run key's texture part: the base colour's array (in the look's encoding) in bits 0-13, the
// emissive texture's (always sRGB) in bits 14-27 (texture_group_bits).
std::uint32_t Renderer::Impl::texture_groups(const Material& m, TexelEncoding encoding) const {
    const auto group = [&](int layer, TexelEncoding e) {
        return layer >= 0 ? static_cast<std::uint32_t>(textures.slot(layer, e).group) : 0u;
    };
    return group(m.texture_layer, encoding) | group(m.emissive_layer, TexelEncoding::Srgb)
                                                  << texture_group_bits;
}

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

bool Renderer::Impl::faces_away(const DrawItem& draw, int level, const BoundingSphere& sphere,
                                glm::vec3 light) const {
    const BoundingSphere& ball = inner_ball(draw.mesh, level);
    if (ball.radius <= 0.0f || glm::distance(sphere.center, light) >= sphere.radius) {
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
    view_covers.clear();
    for (const detail::ShadowPass::View& map : maps) {
        view_runs.push_back(static_cast<std::uint32_t>(shadow_runs.size()));
        const Frustum frustum(map.view_projection);
        caster_keys.clear();
        NdcRect& cover = view_covers.emplace_back();
        for (std::size_t i = 0; i < frame.draws.size(); ++i) {
            if (!frustum.outside(spheres[i]) &&
                !(map.linear &&
                  faces_away(frame.draws[i], draw_levels[i], spheres[i], map.light_position))) {
                caster_keys.emplace_back(static_cast<std::uint64_t>(frame.draws[i].mesh) << 4 |
                                             (draw_mirrored[i] != 0 ? 8u : 0u) | draw_levels[i],
                                         static_cast<std::uint32_t>(i));
                // Where it can write: its bounding sphere, and an impostor's point is as wide
                // as the volume sphere it is drawn as (which need not lie inside).
                cover.unite(projected_rect(spheres[i], map.view_projection));
                if (draw_levels[i] == impostor_level) {
                    cover.unite(
                        projected_rect(transform_sphere(lods[frame.draws[i].mesh].impostor_inner,
                                                        frame.draws[i].world),
                                       map.view_projection));
                }
            }
        }
        std::sort(caster_keys.begin(), caster_keys.end());
        for (const auto& [mesh_level, index] : caster_keys) {
            const DrawItem& draw = frame.draws[index];
            const int level = draw_levels[index];
            const bool mirrored = (mesh_level & 8u) != 0;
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
            std::size_t calls = 0;
            for (std::uint32_t r = view_runs[map]; r < view_runs[map + 1]; ++r) {
                const ShadowRun& run = runs[r];
                const bool impostor = run.level == impostor_level;
                if (impostor != (kind == detail::ShadowPass::Casters::Impostors)) {
                    continue;
                }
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
    ViewOptions shadow_view = view;
    shadow_view.shadows = view.shadows && !view.wireframe;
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
