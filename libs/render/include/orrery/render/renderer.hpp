#pragma once
// The scene renderer: draws a frame described by plain input structs (no scene-graph types) into
// a caller-provided HDR RenderTarget, in linear colour. Turning that into displayable pixels is a
// separate, pluggable ResolvePass (<orrery/render/resolve_pass.hpp>: SrgbResolve here, postfx's
// Pipeline for bloom and tone mapping). It takes decoded meshes and images only; it opens no file.
//
// Conventions: right-handed world, positions in world units, colours linear RGB (convert display
// colours with srgb_to_linear()), angles in degrees, counter-clockwise front faces; back faces are
// culled in every mode.

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/model.hpp>
#include <orrery/geometry/result.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/image.hpp>
#include <orrery/render/pass_timer.hpp>

namespace orrery::render {

/// Most lights of each kind (point, directional, spot) one frame may hold.
inline constexpr int max_lights_per_kind = 16;
/// Most shadow-casting lights one frame may hold: directional and spot lights together (2D depth
/// maps), and point lights (cube depth maps), each.
inline constexpr int max_shadow_maps = 4;
/// The LOD hysteresis (ViewOptions::lod): a level is entered at (1 - this) of its error limit and
/// left above the limit.
inline constexpr float lod_hysteresis = 0.25f;
/// Most textures one renderer holds: GL 4.5's guaranteed minimum of GL_MAX_ARRAY_TEXTURE_LAYERS.
inline constexpr int max_texture_layers = 2048;
/// Largest width or height of an image add_texture() takes: GL 4.5's guaranteed minimum of
/// GL_MAX_TEXTURE_SIZE (the image is scaled down to RendererOptions::texture_size anyway).
inline constexpr int max_texture_size = 16384;

struct Camera {
    glm::mat4 view{1.0f};       ///< world -> view; must be rigid (rotation + translation)
    glm::mat4 projection{1.0f}; ///< view -> clip
};

/// A light's three colours (linear). Defaults as a fixed-function GL_LIGHT0: no ambient, white
/// diffuse and specular.
struct LightColors {
    glm::vec3 ambient{0.0f};
    glm::vec3 diffuse{1.0f};
    glm::vec3 specular{1.0f};
};

/// 1 / (constant + linear * d + quadratic * d^2) for distance d in world units.
struct Attenuation {
    float constant = 1.0f;
    float linear = 0.0f;
    float quadratic = 0.0f;
};

struct PointLight {
    glm::vec3 position{0.0f}; ///< world space
    LightColors colors;
    Attenuation attenuation;
    bool shadows = false; ///< casts shadows (a cube depth map); see ViewOptions::shadows
};

struct DirectionalLight {
    glm::vec3 direction{0.0f, 1.0f, 0.0f}; ///< world space, TOWARDS the light; need not be unit
    LightColors colors;
    /// Casts shadows: an orthographic depth map over the bounding sphere of every draw.
    bool shadows = false;
};

struct SpotLight {
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f}; ///< world space, the way the cone points
    /// Half-angles in degrees: full light inside `inner_cutoff`, a linear fade in cos(angle) to
    /// zero at `outer_cutoff`, dark beyond. inner == outer gives a hard edge (fixed-function
    /// GL_SPOT_CUTOFF with exponent 0). Precondition: 0 <= inner <= outer <= 90.
    float inner_cutoff = 10.0f;
    float outer_cutoff = 10.0f;
    LightColors colors;
    Attenuation attenuation;
    /// Casts shadows: a perspective depth map over the cone (at most 170 degrees wide: beyond an
    /// outer cutoff of 85 degrees the rim of the cone is lit without shadows).
    bool shadows = false;
};

/// How a material's alpha (opacity times the texture's alpha) is used (glTF's alpha modes).
using AlphaMode = geometry::AlphaMode;

/// Blinn-Phong material (linear colours). texture_layer is a layer returned by
/// Renderer::add_texture() or -1 for none; the texture multiplies the lit colour. emissive_layer,
/// the same kind of index, is the emissive texture: with one, the fragment shows
/// lit * texture + emissive * emissive texture (glTF's emissiveTexture, MTL map_Ke: the base
/// colour texture does not dim the emission); without one, (lit + emissive) * texture, the
/// fixed-function rule. Look::Course ignores emissive_layer.
struct Material {
    glm::vec3 diffuse{0.8f};
    glm::vec3 ambient{0.2f};
    glm::vec3 specular{0.0f};
    glm::vec3 emissive{0.0f};
    float shininess = 0.0f; ///< Blinn-Phong exponent, >= 0 (0 = specular everywhere lit)
    int texture_layer = -1;
    int emissive_layer = -1; ///< an emissive texture (a Renderer::add_texture() index) or -1
    /// Opaque: alpha ignored. Mask: fragments whose alpha is below alpha_cutoff are not drawn.
    /// Blend: drawn after every opaque and masked draw and the sky, over them (source-over, in
    /// linear HDR colour; depth tested, not written), back to front among themselves: by the
    /// view-space depth of their mesh's bounding-sphere centre (a per-object order: overlapping
    /// triangles of one mesh are drawn in the mesh's order).
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float opacity = 1.0f;      ///< in [0, 1], multiplied by the texture's alpha
    float alpha_cutoff = 0.5f; ///< AlphaMode::Mask, in [0, 1]
};

/// Index of a mesh uploaded with Renderer::add_mesh().
using MeshId = std::uint32_t;

struct DrawItem {
    MeshId mesh = 0;
    glm::mat4 world{1.0f}; ///< model -> world
    Material material;
    /// The object id the mesh pass writes for picking and ViewOptions::highlight compares with
    /// (highlight + 1); 0: this draw's FrameInput::draws index + 1. Several draws may share one
    /// (the parts of one model). Exact up to 2^24.
    std::uint32_t id = 0;
};

/// A polyline in world space (the scene's Catmull-Rom paths, sampled by the caller).
struct Path {
    std::vector<glm::vec3> points;
    glm::vec3 color{1.0f};
    bool closed = true; ///< drawn as a line loop
};

/// Everything one frame shows.
struct FrameInput {
    Camera camera;
    /// Global ambient light, multiplied by each material's ambient colour. (1,1,1) reproduces the
    /// course's glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {1,1,1,1}).
    glm::vec3 ambient_light{1.0f};
    std::vector<PointLight> point_lights;
    std::vector<DirectionalLight> directional_lights;
    std::vector<SpotLight> spot_lights;
    std::vector<DrawItem> draws;
    std::vector<Path> paths;
    glm::vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};
};

/// How lit meshes are shaded.
enum class Look {
    /// Per-fragment Blinn-Phong in linear light (mesh.vert, mesh.frag): FrameInput's colours are
    /// linear, the target receives linear HDR colour for an sRGB or postfx resolve.
    Modern,
    /// The course's reference engine: OpenGL 2.1 fixed-function lighting per vertex, Gouraud
    /// interpolated (course.vert, course.frag; the formula is in course.vert). FrameInput's
    /// colours are display values (a scene file's 0-255 / 255, not linearised), spot lights use
    /// outer_cutoff as GL_SPOT_CUTOFF with exponent 0, textures modulate, and the target receives
    /// the clamped display colour: present it unencoded (SrgbResolve with gamma 1).
    Course,
};

/// Debug views and switches.
struct ViewOptions {
    Look look = Look::Modern;   ///< lit meshes; wireframes, axes, paths and normals are the same
    bool wireframe = false;     ///< polygon mode line, unlit, wireframe_color
    bool axes = false;          ///< world X (red), Y (green), Z (blue) through the origin
    bool paths = false;         ///< FrameInput::paths as lines
    bool normals = false;       ///< a line along each vertex normal, normal_color
    float explode = 0.0f;       ///< move triangles along their face normals (world units); 0 = off
    float axis_length = 100.0f; ///< the axes run from -axis_length to +axis_length
    float normal_length = 0.1f; ///< world units
    glm::vec3 wireframe_color{1.0f};
    glm::vec3 normal_color{1.0f, 1.0f, 0.0f};
    bool instancing = true; ///< draws sharing a mesh go out as one instanced draw
    /// Leave out draws whose bounding sphere is wholly outside the view frustum (conservative:
    /// the picture is the same either way; RenderStats counts what was left out).
    bool culling = true;
    /// Level of detail: a draw whose mesh has coarser levels (RendererOptions::lod_levels) is
    /// drawn with the coarsest whose error, projected to the target, is at most
    /// lod_error_pixels (select_lod() in <orrery/render/lod.hpp>, hysteresis lod_hysteresis);
    /// its shadows use the same level. Only for Look::Modern without wireframe (the course
    /// look lights vertices, a wireframe shows them). Off by default here, since the picture
    /// changes (by about lod_error_pixels at silhouettes); stage::default_view() turns it on.
    bool lod = false;
    float lod_error_pixels = 0.5f; ///< > 0, target pixels
    /// With `lod`: a draw whose bounding sphere is less than this many pixels across (entered
    /// below (1 - lod_hysteresis) of it) is drawn as a sphere impostor: one point sprite, shaded
    /// per pixel as the sphere of its mesh's volume (render::volume_sphere(); meshes without a
    /// volume keep their triangles), its texture's mean colour, lit, shadowed and casting as the
    /// mesh. Only pixels whose centre lies inside the sphere's outline are drawn, as a
    /// triangle's. 0 = never. Not with explode or the normals view (they need triangles).
    float impostor_pixels = 8.0f;
    bool sky = true; ///< draw the sky (Renderer::set_sky()) behind everything
    /// Shadows of the lights that cast them (PointLight::shadows, ...); false: none at all, and
    /// no shadow pass runs.
    bool shadows = true;
    /// Runs the geometry (explode) stage even when explode == 0 (for testing that it is neutral).
    bool force_geometry_stage = false;
    /// The selection: the object (DrawItem::id - 1; by default its FrameInput::draws index) whose
    /// fragments are tinted towards highlight_color (by highlight_strength, 0..1); -1 = nothing
    /// selected.
    int highlight = -1;
    glm::vec3 highlight_color{1.0f, 0.55f, 0.1f};
    float highlight_strength = 0.45f;
};

struct RendererOptions {
    /// Largest width or height a texture keeps, in [1, max_texture_size]: a larger image is
    /// scaled down to fit (aspect ratio kept); a smaller one keeps its own size. Textures of one
    /// size share one texture array.
    int texture_size = 1024;
    /// Side of the depth map of each shadowed directional or spot light, pixels (>= 16).
    int shadow_map_size = 2048;
    /// Side of each face of a shadowed point light's cube depth map, pixels (>= 16).
    int point_shadow_map_size = 1024;
    /// Coarser levels add_mesh() makes of each mesh (render::lod_chain(), halving the triangles
    /// each time), in [0, 6]; 0: none, and no sphere impostors either (ViewOptions::
    /// impostor_pixels; the impostor is level 7).
    int lod_levels = 3;
    /// Meshes with more triangles get no coarser levels (simplifying them would take long at
    /// start-up: about a second per million triangles).
    std::size_t lod_max_triangles = 100000;
};

/// What the last render() did.
struct RenderStats {
    std::size_t mesh_draw_calls = 0;     ///< draw calls for the meshes (normals view excluded)
    std::size_t objects = 0;             ///< draws submitted (FrameInput::draws)
    std::size_t triangles = 0;           ///< triangles drawn
    std::size_t objects_culled = 0;      ///< draws left out by frustum culling
    std::size_t triangles_culled = 0;    ///< their triangles
    std::size_t lod_objects = 0;         ///< drawn draws at a coarser level than the full mesh
    std::size_t lod_triangles_saved = 0; ///< their full meshes' triangles minus those drawn
    std::size_t impostors = 0; ///< of lod_objects, those drawn as sphere impostors (points)
    /// Depth maps the frame's shadows use (a point light's cube counts 6), drawn or reused.
    std::size_t shadow_maps = 0;
    /// Of those, the maps kept from the frame before, not drawn: every map looks the same way at
    /// the same casters (no light and no caster moved).
    std::size_t shadow_maps_reused = 0;
    /// Of the drawn ones, the maps no caster reaches (a cube face with nothing in it; casters
    /// wholly facing away from a light inside them, such as a sun around its light, are not
    /// casters of that light): cleared once, then neither cleared nor drawn while they stay so.
    std::size_t shadow_maps_empty = 0;
    /// Texels of the drawn maps cleared before drawing: in each map only the rectangle its
    /// casters of the last drawing could reach (their bounding spheres' projection), not the
    /// whole map (the first drawing of a map clears it whole).
    std::size_t shadow_texels_cleared = 0;
    std::size_t shadow_draw_calls = 0; ///< draw calls of the shadow passes
    /// The sky came from its cached picture (drawn once the camera's rotation, projection and
    /// the target's size stayed the same for two frames; the same pixels as drawing it).
    bool sky_cached = false;
    /// Triangles drawn into the depth maps: each map draws the casters whose bounding sphere
    /// touches its frustum (a point light's caster is in one or two of its cube's six faces).
    std::size_t shadow_triangles = 0;
};

/// Owns the GPU resources of a scene (meshes, textures, shaders, per-object buffers).
/// Requires a current GL 4.5 core context for its whole life.
class Renderer {
public:
    /// Compiles the lit mesh shader (the others, for wireframe, explode, normals and lines, at
    /// the first render() that needs them). Fails with a file:line message when one does not
    /// compile; render() fails so for a program compiled later.
    [[nodiscard]] static Result<Renderer> create(const RendererOptions& options = {});
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;
    ~Renderer();

    /// Uploads a mesh (through upload_mesh()) and returns its id (0, 1, 2, ... in call order),
    /// with its coarser levels of detail (RendererOptions::lod_levels, lod_max_triangles).
    MeshId add_mesh(const geometry::MeshData& mesh, std::string_view label = "mesh");
    [[nodiscard]] std::size_t mesh_count() const noexcept;

    /// Adds a decoded image as the next texture (0, 1, 2, ... in call order): Material's
    /// texture_layer. It keeps its size up to RendererOptions::texture_size a side; the arrays
    /// and mipmaps are made at the next render() (all added images at once, in parallel).
    /// Precondition: width and height in [1, max_texture_size], fewer than max_texture_layers
    /// textures so far.
    int add_texture(const Image& image, std::string_view label = "texture");
    [[nodiscard]] int texture_count() const noexcept;

    /// Largest side of a sky image: cube faces are resized to at most this, an equirectangular
    /// image to at most twice this wide and this high (keeping its shape).
    static constexpr int max_sky_size = 2048;
    /// The sky, drawn after the opaque meshes wherever they left the far plane, without depth
    /// writes, following the camera's rotation only. `images` holds one equirectangular image
    /// (the centre column looks down -Z, +X a quarter to the right, the top row up +Y) or six cube
    /// faces +X -X +Y -Y +Z -Z (square, of one size, as seen from inside the cube: GL's cube map
    /// convention); they are sRGB. An empty span removes the sky. Precondition: 0, 1 or 6 images,
    /// as described, each 1 to max_texture_size pixels a side.
    void set_sky(std::span<const Image> images);
    [[nodiscard]] bool has_sky() const noexcept;

    /// Draws `frame` into `target` (binds it, sets the viewport, clears colour and depth).
    /// When `target` has a second colour attachment of format ColorFormat::R32Ui, the mesh pass
    /// writes there each fragment's object id: its FrameInput::draws index + 1 (no_object = 0
    /// where no mesh is; <orrery/render/pixel_probe.hpp> reads it back). Ids are exact up to 2^24
    /// draws. Shadowed lights (ViewOptions::shadows) first draw their depth maps. Fails when a
    /// draw names an unknown mesh or texture layer, a light kind exceeds max_lights_per_kind or
    /// more than max_shadow_maps lights of the 2D (directional + spot) or cube (point) kind cast
    /// shadows.
    [[nodiscard]] Status render(const FrameInput& frame, const ViewOptions& view,
                                const RenderTarget& target);

    [[nodiscard]] const RenderStats& stats() const noexcept;

    /// Times the draws of each render() as Pass::Scene with `timer` (nullptr, the default: no
    /// timing). The timer must outlive the renderer or be unset first.
    void set_pass_timer(PassTimer* timer) noexcept;

private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace orrery::render
