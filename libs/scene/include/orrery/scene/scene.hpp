#pragma once
// The scene value: what an XML scene file says, validated, with every path resolved. Loading it
// touches the file system only to read the XML and to check that each referenced model and texture
// file exists; model contents are read by load_models() (models.hpp). The dialect, its defaults
// and its path rule are documented in docs/scene-format.md.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include <orrery/geometry/result.hpp>
#include <orrery/scene/transform.hpp>

namespace orrery::scene {

/// `<window width height/>`, in pixels. Default 512×512 when the element is absent.
struct Window {
    int width = 512;
    int height = 512;
    friend bool operator==(const Window&, const Window&) = default;
};

/// `<camera>`: gluLookAt and gluPerspective semantics. The vertical field of view is in degrees;
/// aspect = window width / height.
struct Camera {
    glm::vec3 position{0.0F};
    glm::vec3 look_at{0.0F};
    glm::vec3 up{0.0F, 1.0F, 0.0F}; ///< as written (not normalised); never parallel to the view
    float fov_degrees = 60.0F;      ///< in (0, 180)
    float z_near = 1.0F;            ///< > 0
    float z_far = 1000.0F;          ///< > z_near
    friend bool operator==(const Camera&, const Camera&) = default;
};

enum class LightType { Point, Directional, Spot };

/// A `<light>`, in world space. Colours are the XML's 0–255 divided by 255: display values, as the
/// course's engine showed them (the renderer decodes them to linear: docs/scene-format.md, "The
/// colour rule").
struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0F};    ///< point and spot lights
    glm::vec3 direction{0.0F};   ///< unit length. directional: TOWARDS the light; spot: where the
                                 ///< cone points. Zero for point lights.
    float cutoff_degrees = 0.0F; ///< spot: half-angle of full intensity, in (0, 90]
    float outer_cutoff_degrees = 0.0F; ///< spot: half-angle where light reaches 0, in
                                       ///< [cutoff, 90]; equal to cutoff = hard edge
    glm::vec3 diffuse{1.0F};
    glm::vec3 specular{1.0F};
    glm::vec3 ambient{0.0F};
    float constant = 1.0F; ///< attenuation 1 / (constant + linear·d + quadratic·d²); point, spot
    float linear = 0.0F;
    float quadratic = 0.0F;
    bool shadows = false; ///< `shadows="true"` (Orrery's extension): the light casts shadows
    int line = 0;         ///< line of the <light> element
    friend bool operator==(const Light&, const Light&) = default;
};

/// A model's `<color>`: display colours in [0, 1] (0–255 / 255, as for lights) and the Phong
/// exponent in [0, 128].
/// The defaults are the course's, used per missing child of <color>.
struct Material {
    glm::vec3 diffuse{200.0F / 255.0F};
    glm::vec3 ambient{50.0F / 255.0F};
    glm::vec3 specular{0.0F};
    glm::vec3 emissive{0.0F};
    float shininess = 0.0F;
    friend bool operator==(const Material&, const Material&) = default;
};

/// One entry of the model or texture table: a distinct file, loaded once however often used.
struct FileEntry {
    std::filesystem::path path; ///< resolved: scene folder / written path, lexically normal
    std::string file;           ///< as first written in the XML (after `\` → `/`)
    int line = 0;               ///< line of the first element that names it
    friend bool operator==(const FileEntry&, const FileEntry&) = default;
};

/// `<skybox>`, an extension of the course's dialect (docs/scene-format.md): the images of the sky
/// drawn behind everything. Either one equirectangular image (`file`: longitude along the width,
/// from -Z through +X, the top row looking up +Y) or the six faces of a cube map (`right left top
/// bottom front back` = +X -X +Y -Y +Z -Z, as GL_TEXTURE_CUBE_MAP_POSITIVE_X onwards).
struct Skybox {
    /// One image (equirectangular) or six (the cube faces, +X -X +Y -Y +Z -Z); resolved, existing
    /// regular files.
    std::vector<FileEntry> images;
    int line = 0; ///< the <skybox> element's line
    [[nodiscard]] bool cube() const noexcept { return images.size() == 6; }
    friend bool operator==(const Skybox&, const Skybox&) = default;
};

/// A `<model>` inside a group's `<models>`.
struct ModelInstance {
    std::uint32_t model = 0;              ///< index into Scene::models
    std::optional<std::uint32_t> texture; ///< index into Scene::textures
    Material material;
    /// Whether the <model> has a <color> (else `material` is the defaults): a model file's own
    /// materials (OBJ/MTL, glTF) are drawn unless the XML gives one (docs/scene-format.md).
    bool color_given = false;
    int line = 0;
    friend bool operator==(const ModelInstance&, const ModelInstance&) = default;
};

inline constexpr std::uint32_t no_parent = std::numeric_limits<std::uint32_t>::max();

/// A `<group>`. Nodes are stored in pre-order (document order, parents before children), so a
/// single forward pass over Scene::nodes visits every parent before its children.
struct Node {
    std::uint32_t parent = no_parent; ///< index into Scene::nodes; no_parent for the top group
    std::uint32_t first_op = 0;       ///< this group's <transform>: Scene::ops[first_op, +op_count)
    std::uint32_t op_count = 0;
    std::uint32_t first_instance = 0; ///< its <models>: Scene::instances[first_instance, +count)
    std::uint32_t instance_count = 0;
    std::uint32_t depth = 0; ///< 0 for the top-level group
    int line = 0;
    friend bool operator==(const Node&, const Node&) = default;
};

/// A whole scene file.
struct Scene {
    std::filesystem::path source; ///< the XML file as given to the loader
    Window window;
    Camera camera;
    bool lit = false; ///< the file has a <lights> element; without one the scene is unlit
    std::vector<Light> lights;
    std::vector<Node> nodes; ///< pre-order; nodes[0] is the top-level group
    std::vector<TransformOp> ops;
    std::vector<ModelInstance> instances;
    std::vector<FileEntry> models;
    std::vector<FileEntry> textures;
    std::optional<Skybox> skybox; ///< the scene's <skybox>, if it has one

    [[nodiscard]] std::span<const TransformOp> ops_of(const Node& node) const {
        return std::span<const TransformOp>(ops).subspan(node.first_op, node.op_count);
    }
    [[nodiscard]] std::span<const ModelInstance> instances_of(const Node& node) const {
        return std::span<const ModelInstance>(instances).subspan(node.first_instance,
                                                                 node.instance_count);
    }
    friend bool operator==(const Scene&, const Scene&) = default;
};

// Limits of the scene reader (docs/LIMITS.md). Each is far above any real scene; each ends hostile
// input with one clear error instead of minutes of parsing (tinyxml2's attribute handling is
// quadratic in the attributes of one element) or a million lines of messages.

/// The largest scene file: 32 MiB (the demo scene has 30 KiB).
inline constexpr std::uint64_t max_scene_file_bytes = std::uint64_t{32} << 20;
/// Elements (start tags) in one scene file.
inline constexpr std::uint64_t max_scene_elements = 1'000'000;
/// Attributes of one element (a spot light with every option has 12).
inline constexpr std::size_t max_attributes_per_element = 32;
/// A `file` attribute's length in bytes (Linux's PATH_MAX).
inline constexpr std::size_t max_scene_path_bytes = 4096;
/// Problems a LoadReport lists; the rest are counted in a last entry `... and N more errors`.
inline constexpr std::size_t max_reported_errors = 10;
/// Camera position, lookAt and up components must lie within ±this: beyond, the single-precision
/// view matrix (squares of differences of coordinates) overflows.
inline constexpr float max_camera_coordinate = 1e18F;
/// A group's transforms, with those around it, may scale its models by at most this factor and
/// move them at most this far from the origin (bounded over all times): beyond, the
/// single-precision world matrices, and the view matrix times them, overflow.
inline constexpr float max_world_coordinate = 1e18F;

/// Every problem a scene file has, in document order, and the scene when there is none.
struct LoadReport {
    std::optional<Scene> scene; ///< set exactly when errors is empty
    /// Each names the file and, where there is one, the line. At most max_reported_errors
    /// problems, those with the smallest lines; when there were more, a last entry (line 0) says
    /// `... and N more errors`.
    std::vector<Error> errors;
    [[nodiscard]] bool ok() const noexcept { return errors.empty(); }
};

/// Reads and validates the scene at `xml` (a regular file of at most max_scene_file_bytes). On
/// failure the Error is the first problem found.
[[nodiscard]] Result<Scene> load_scene(const std::filesystem::path& xml);

/// As load_scene(), but keeps going after a problem where that makes sense and reports all.
[[nodiscard]] LoadReport load_scene_report(const std::filesystem::path& xml);

/// Parses scene text that claims to come from `source`: errors name `source`, and relative file
/// paths resolve against its folder (the referenced files must exist). The limits above apply to
/// the text as they do to a file.
[[nodiscard]] LoadReport parse_scene(std::string_view xml_text,
                                     const std::filesystem::path& source);

/// The path rule for `file` attributes: `\` is read as `/`; the path must be relative, non-empty,
/// at most max_scene_path_bytes long and stay inside `scene_folder` (`..` may not climb above it;
/// checked lexically). Returns scene_folder / path, lexically normal, or an Error with an empty
/// file and line 0.
[[nodiscard]] Result<std::filesystem::path>
resolve_scene_path(std::string_view written, const std::filesystem::path& scene_folder);

/// Levenshtein distance between two strings (ASCII case-insensitive): for the did-you-mean hints.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

} // namespace orrery::scene
