#pragma once
// Renderer's private state (Renderer::Impl) and the types and constants its parts share:
// renderer.cpp (creation, meshes and textures, the mesh and line passes), renderer_pack.cpp (the
// camera pass's objects, materials and lights), renderer_levels.cpp (bounding spheres, levels of
// detail and impostors), renderer_programs.cpp (the shader programs) and renderer_shadows.cpp
// (the shadow pass's casters).

#include <glad/gl.h>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <orrery/render/buffer.hpp>
#include <orrery/render/culling.hpp>
#include <orrery/render/mesh.hpp>
#include <orrery/render/renderer.hpp>
#include <orrery/render/shader.hpp>
#include <orrery/render/texture_array.hpp>

#include "shadow_pass.hpp"
#include "sky_pass.hpp"
#include "texture_set.hpp"

namespace orrery::render {

namespace detail {

// The level of detail of a sphere impostor (ViewOptions::impostor_pixels): the mesh's volume
// sphere drawn as one point. Its GPU mesh is one vertex (the sphere's centre, its radius in the
// texture coordinate u) drawn as GL_POINTS by the IMPOSTOR variant of mesh.vert and mesh.frag,
// which size the point (impostor.vert) and shade it as the sphere, and in the shadow pass by
// shadow_depth.vert (impostor.vert too) and shadow_depth.frag where u_Impostor (at this
// location) is 1.
inline constexpr int impostor_level = 7;
inline constexpr int impostor_uniform = 20;

// A run key holds two texture-array groups (base colour, emissive) of 14 bits each: enough, as
// a renderer holds at most max_texture_layers textures, so as many groups at the most.
inline constexpr unsigned texture_group_bits = 14;
inline constexpr int texture_group_mask = (1 << texture_group_bits) - 1;
static_assert(max_texture_layers <= texture_group_mask + 1,
              "a texture group index must fit a run key's texture_group_bits");

inline constexpr std::size_t material_texels = 5; // mesh.frag's layout

inline bool blended(const DrawItem& draw) {
    return draw.material.alpha_mode == AlphaMode::Blend;
}

// A colour as a vec4 for the GPU's std140 blocks and texel buffers, `w` in its fourth component.
inline glm::vec4 rgb(glm::vec3 c, float w = 0.0f) {
    return {c, w};
}

// Per-instance vertex attributes (mesh.vert, normals.vert), one Instance per drawn object in
// slot order, read through vertex-buffer binding 1 with divisor 1: a draw of objects
// [begin, end) is one glDrawElementsInstancedBaseInstance(count = end - begin, base = begin).
// (Fetching the matrices with texelFetch from a buffer texture made llvmpipe's instanced draws
// 2.7x slower than one draw per object; attributes are fetched by its vertex loader.)
inline constexpr unsigned instance_binding = 1;
inline constexpr unsigned attribute_world = 3;         // mat4: 3, 4, 5, 6
inline constexpr unsigned attribute_normal_matrix = 7; // mat3: 7, 8, 9
inline constexpr unsigned attribute_object = 10;       // int: the slot, indexes u_Materials
struct Instance {
    glm::vec4 world[4];
    glm::vec3 normal_matrix[3];
    std::int32_t object;
};
static_assert(sizeof(Instance) == 104);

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

inline ProgramKind lit_kind(int features) {
    return static_cast<ProgramKind>(static_cast<int>(ProgramKind::Lit) + features);
}

// Whether `world` mirrors (a negative determinant: an odd number of negative scales), which
// reverses the winding of every triangle it draws.
inline bool mirrors(const glm::mat4& world) {
    return glm::determinant(glm::mat3(world)) < 0.0f;
}

} // namespace detail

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
        // Model space, around the bounding sphere's centre: a sphere holding both the bounding
        // sphere and the volume sphere an impostor's point is drawn as (which need not lie
        // inside the bounding sphere): where an impostor can write into a shadow map.
        BoundingSphere impostor_reach;
    };
    std::vector<Lods> lods;

    detail::TextureSet textures;

    Program programs[static_cast<int>(detail::ProgramKind::Count)];
    // The programs that light (the lit variants, ProgramKind::Lit + LitFeature bits, and
    // LitExplode, Course, CourseExplode) per number of point, directional and spot lights,
    // compiled in so that their light loops unroll and a kind with none is left out: the demo's
    // scene pass takes 19 ms with its one point light compiled in, 24 ms with the count read
    // from the block (in the course look 21 against 28 ms). Keyed as program() computes it.
    std::map<std::uint32_t, Program> counted_programs;
    TextureBuffer materials;
    Buffer instances;
    Buffer lights;
    Buffer line_vertices;
    GlVertexArray line_vao;
    detail::SkyPass sky;
    detail::ShadowPass shadows;

    // Reused every frame so steady-state rendering does not allocate.
    std::vector<std::uint32_t> order;            // drawn objects (culled ones left out), by run
    std::vector<std::uint64_t> run_keys;         // per draw: mesh << 32 | texture group
    std::vector<detail::Instance> instance_data; // per slot of `order`
    std::vector<glm::vec4> material_data;        // per slot of `order`
    std::vector<float> view_depth;               // per draw: sort_blended()'s key
    std::vector<detail::LineVertex> line_data;
    std::vector<BoundingSphere> spheres;     // per draw, world space
    std::vector<std::uint8_t> draw_mirrored; // per draw: mirrors(world), for both passes' runs
    std::vector<std::uint8_t> draw_levels;   // per draw: its LOD level, kept for the hysteresis
    detail::LightBlock light_block{};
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
    std::vector<detail::Instance> shadow_instance_data, previous_shadow_instance_data;
    std::vector<ShadowRun> shadow_runs, previous_shadow_runs;
    std::vector<std::uint32_t> view_runs; // per map: its first run; one past the last at the end
    std::vector<std::uint32_t> view_impostor_runs; // per map: its first impostor run (or its end)
    std::vector<NdcRect> view_covers; // per map: where its casters' bounding spheres land
    std::vector<detail::ShadowPass::View> previous_shadow_views;
    // pack_shadow_casters()'s: per draw, its reach, its run key and that key's rank among the
    // frame's distinct keys; per map, the casters found and their order grouped by key.
    std::vector<BoundingSphere> caster_reach;
    std::vector<std::uint32_t> caster_rank, caster_found, caster_order, rank_starts;
    std::vector<std::uint64_t> caster_keys, distinct_keys;
    RenderStats stats;
    PassTimer* timer = nullptr;
    float point_scale = 0.0f;       // the target's pixels per clip-space unit (select_levels())
    bool emissive_textures = false; // a drawn material has one (pack_objects())
    glm::ivec3 light_counts{0};     // the frame's point, directional, spot lights (pack_lights())

    [[nodiscard]] Result<const Program*> program(detail::ProgramKind kind);
    /// program(kind), in use, with the camera's u_View and u_Projection set.
    [[nodiscard]] Result<const Program*> use_with_camera(detail::ProgramKind kind,
                                                         const Camera& camera);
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
                                     detail::MeshPass pass);
    [[nodiscard]] Status draw_normals(const FrameInput& frame, const ViewOptions& view);
    [[nodiscard]] Status draw_lines(const FrameInput& frame, const ViewOptions& view);
    void compute_spheres(const FrameInput& frame);
    void select_levels(const FrameInput& frame, const ViewOptions& view, int width, int height);
    [[nodiscard]] const GpuMesh& level_mesh(MeshId mesh, int level) const {
        return level == 0 ? meshes[mesh]
               : level == detail::impostor_level
                   ? *lods[mesh].impostor
                   : lods[mesh].meshes[static_cast<std::size_t>(level - 1)];
    }
    [[nodiscard]] const BoundingSphere& inner_ball(MeshId mesh, int level) const {
        return level == detail::impostor_level ? lods[mesh].impostor_inner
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

} // namespace orrery::render
