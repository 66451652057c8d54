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
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/result.hpp>
#include <orrery/render/framebuffer.hpp>
#include <orrery/render/image.hpp>

namespace orrery::render {

/// Most lights of each kind (point, directional, spot) one frame may hold.
inline constexpr int max_lights_per_kind = 16;
/// Most textures one renderer holds: GL 4.5's guaranteed minimum of GL_MAX_ARRAY_TEXTURE_LAYERS.
inline constexpr int max_texture_layers = 2048;
/// Largest width or height of an image add_texture() takes: GL 4.5's guaranteed minimum of
/// GL_MAX_TEXTURE_SIZE (the image is resized to RendererOptions::texture_size anyway).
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
};

struct DirectionalLight {
    glm::vec3 direction{0.0f, 1.0f, 0.0f}; ///< world space, TOWARDS the light; need not be unit
    LightColors colors;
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
};

/// Blinn-Phong material (linear colours). texture_layer is a layer returned by
/// Renderer::add_texture() or -1 for none; the texture multiplies the lit colour.
struct Material {
    glm::vec3 diffuse{0.8f};
    glm::vec3 ambient{0.2f};
    glm::vec3 specular{0.0f};
    glm::vec3 emissive{0.0f};
    float shininess = 0.0f; ///< Blinn-Phong exponent, >= 0 (0 = specular everywhere lit)
    int texture_layer = -1;
};

/// Index of a mesh uploaded with Renderer::add_mesh().
using MeshId = std::uint32_t;

struct DrawItem {
    MeshId mesh = 0;
    glm::mat4 world{1.0f}; ///< model -> world
    Material material;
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
    /// Runs the geometry (explode) stage even when explode == 0 (for testing that it is neutral).
    bool force_geometry_stage = false;
};

struct RendererOptions {
    /// Every texture is resized to this square size in the texture array (a power of two).
    int texture_size = 1024;
};

/// What the last render() did.
struct RenderStats {
    std::size_t mesh_draw_calls = 0; ///< draw calls for the meshes (normals view excluded)
    std::size_t objects = 0;
    std::size_t triangles = 0;
};

/// Owns the GPU resources of a scene (meshes, textures, shaders, per-object buffers).
/// Requires a current GL 4.5 core context for its whole life.
class Renderer {
public:
    /// Compiles the shaders. Fails with a file:line message when one does not compile.
    [[nodiscard]] static Result<Renderer> create(const RendererOptions& options = {});
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;
    ~Renderer();

    /// Uploads a mesh (through upload_mesh()) and returns its id (0, 1, 2, ... in call order).
    MeshId add_mesh(const geometry::MeshData& mesh, std::string_view label = "mesh");
    [[nodiscard]] std::size_t mesh_count() const noexcept;

    /// Adds a decoded image as the next texture layer (0, 1, 2, ... in call order); it is resized
    /// to RendererOptions::texture_size. Precondition: width and height in [1,
    /// max_texture_size], fewer than max_texture_layers textures so far.
    int add_texture(const Image& image, std::string_view label = "texture");
    [[nodiscard]] int texture_count() const noexcept;

    /// Draws `frame` into `target` (binds it, sets the viewport, clears colour and depth).
    /// Fails when a draw names an unknown mesh or texture layer, or a light kind exceeds
    /// max_lights_per_kind.
    [[nodiscard]] Status render(const FrameInput& frame, const ViewOptions& view,
                                const RenderTarget& target);

    [[nodiscard]] const RenderStats& stats() const noexcept;

private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace orrery::render
