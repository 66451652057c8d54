#pragma once
// Models as people have them: a mesh, its materials and which triangles use which material, read
// from a Wavefront OBJ file and its MTL material libraries (docs/formats.md says what is read and
// what is ignored). The renderer draws one part per material: mesh.indices[first_index, +count).
//
// Errors (a malformed statement, an index out of range, a missing .mtl, a face with fewer than 3
// corners, a file without faces) are `file:line: what is wrong`; things a real file may carry that
// Orrery does not use (an undefined material, an unknown MTL statement, a texture found only by its
// file name) are warnings, `file:line: message` values in ModelData::warnings, not errors.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/result.hpp>

namespace orrery::geometry {

/// The largest .mtl material library read_obj() reads: 64 MiB (a real one is kilobytes).
inline constexpr std::uint64_t max_material_file_bytes = std::uint64_t{64} << 20;

/// How a material's opacity is used (glTF's alpha modes; an MTL with d < 1 is Blend).
enum class AlphaMode { Opaque, Mask, Blend };

/// A texture a material names: the image file (or the encoded image a glTF file embeds) and the
/// uv transform given with it.
struct TextureRef {
    /// The image, resolved: relative names against the folder of the file that names it (the
    /// .mtl, the .gltf), `\` read as `/`, lexically normal. Empty: no texture, or an embedded
    /// one. Existence is checked by read_gltf (a missing image is an error), not by parse_mtl.
    std::filesystem::path path;
    /// An image embedded in the model file (a glTF data URI or buffer view): the encoded bytes
    /// (PNG, JPEG), decoded by whoever draws it. Empty for an image file.
    std::vector<std::byte> embedded;
    /// For messages about an embedded image: where it is, `file.glb: images[0]`.
    std::string label;
    glm::vec2 offset{0.0f}; ///< MTL `-o u v`: added to the texture coordinates
    glm::vec2 scale{1.0f};  ///< MTL `-s u v`: multiplies the texture coordinates (before offset)

    [[nodiscard]] bool empty() const noexcept { return path.empty() && embedded.empty(); }
    friend bool operator==(const TextureRef&, const TextureRef&) = default;
};

/// A surface material in Blinn-Phong terms. Defaults are the course's <color> defaults, used for
/// anything a material library does not say. Colours are display values like the XML's <color>
/// (MTL: the values the fixed-function pipeline showed), decoded with the sRGB curve when drawn,
/// unless `linear` (glTF's factors are linear by the specification).
struct Material {
    std::string name;                   ///< as in `newmtl`/`usemtl`; "" for the default material
    glm::vec3 ambient{50.0f / 255.0f};  ///< MTL Ka
    glm::vec3 diffuse{200.0f / 255.0f}; ///< MTL Kd
    glm::vec3 specular{0.0f};           ///< MTL Ks
    glm::vec3 emissive{0.0f};           ///< MTL Ke (may exceed 1: an HDR emitter)
    float shininess = 0.0f;             ///< the Phong exponent, MTL Ns as written (0..1000)
    float opacity = 1.0f;               ///< MTL d, or 1 - Tr; in [0, 1]
    AlphaMode alpha_mode = AlphaMode::Opaque; ///< Blend when opacity < 1
    float alpha_cutoff = 0.5f;                ///< for AlphaMode::Mask
    TextureRef diffuse_texture;               ///< MTL map_Kd (multiplies the diffuse colour)
    TextureRef emissive_texture;              ///< MTL map_Ke
    bool linear = false; ///< the colours are linear RGB (glTF), not display values (MTL)
    /// Whether a material library defined it (false: the default material, or a name `usemtl`
    /// used that no library defines, which is drawn with the defaults).
    bool defined = false;

    friend bool operator==(const Material&, const Material&) = default;
};

/// A run of triangles drawn with one material: one draw call.
struct MeshPart {
    std::uint32_t first_index = 0; ///< into MeshData::indices; a multiple of 3
    std::uint32_t index_count = 0; ///< a multiple of 3, > 0
    std::uint32_t material = 0;    ///< into ModelData::materials
    friend bool operator==(const MeshPart&, const MeshPart&) = default;
};

/// A mesh with its materials. Invariants: `parts` cover mesh.indices from 0 to the end in order,
/// without gaps, one part per material used (materials appear in the order the file first uses
/// them, so a file without `usemtl` is one part with the default material); every material is
/// used by exactly one part.
struct ModelData {
    MeshData mesh;
    std::vector<Material> materials;
    std::vector<MeshPart> parts;
    std::vector<Error> warnings; ///< `file:line: message`, in file order; for the user, not fatal

    friend bool operator==(const ModelData&, const ModelData&) = default;
};

/// The materials of an MTL file, in file order, and its warnings.
struct MaterialLibrary {
    std::vector<Material> materials;
    std::vector<Error> warnings;
    friend bool operator==(const MaterialLibrary&, const MaterialLibrary&) = default;
};

/// Reads an OBJ file with its material libraries: each `mtllib` names files relative to the OBJ's
/// folder, which must exist and parse (else an Error at the mtllib line, or in the .mtl); each
/// `usemtl` name is looked up in them (the first definition wins).
[[nodiscard]] Result<ModelData> read_obj(const std::filesystem::path& path);

/// Parses OBJ text without opening anything: `mtllib` is skipped, and materials carry only the
/// names `usemtl` gives them, with the default values (defined = false). The mesh and the parts are
/// those read_obj gives. `file_name` only labels errors.
[[nodiscard]] Result<ModelData> parse_obj_model(std::string_view text,
                                                const std::string& file_name);

/// Parses MTL text; texture names are resolved against `folder` (normally the .mtl's folder).
/// `file_name` labels errors and warnings.
[[nodiscard]] Result<MaterialLibrary> parse_mtl(std::string_view text, const std::string& file_name,
                                                const std::filesystem::path& folder);

/// Checks the ModelData invariants (and validate(mesh)); the error names the first one broken.
[[nodiscard]] Status validate(const ModelData& model);

/// The triangles of `part` as a mesh of their own: the vertices they use, in order of first use,
/// renumbered (tangents kept when the model has them). Precondition: `part` lies inside
/// model.mesh.indices (validate(model) holds).
[[nodiscard]] MeshData part_mesh(const ModelData& model, const MeshPart& part);

/// The largest glTF file (.gltf JSON or .glb) read_gltf reads: 2 GiB (a GLB's sizes are 32-bit).
/// External .bin buffers and images count separately, each bounded the same way.
inline constexpr std::uint64_t max_gltf_file_bytes = std::uint64_t{2} << 30;

/// Reads a glTF 2.0 file (.gltf with external or data-URI buffers and images, or .glb) with
/// Debian's tinygltf, as one model in the file's own units: every mesh primitive of the default
/// scene (else of scene 0; else every root node) transformed by its node's world matrix (TRS or
/// matrix, parents first), triangles only; primitives sharing a material are one part. Materials:
/// base colour factor and texture -> diffuse, emissive factor and texture -> emissive,
/// metallic-roughness -> Blinn-Phong by the rule in docs/formats.md ("glTF"), alpha modes kept,
/// linear = true. External images are TextureRef::path (checked to exist), embedded ones
/// TextureRef::embedded. Cameras, lights, animations, skins, morph targets and extensions other
/// than the three read are not read (a warning says so). A .glb in the direct reader's subset is
/// read without tinygltf (read_gltf_into(), docs/formats.md "Fast .glb loading").
/// Errors name the file and the JSON element: `x.gltf: accessors[2]: ...`.
[[nodiscard]] Result<ModelData> read_gltf(const std::filesystem::path& path);

/// Which reader read_gltf_into() uses.
enum class GltfReader {
    /// The direct .glb reader when the file is in its subset (docs/formats.md, "Fast .glb
    /// loading": one buffer, one triangle primitive with float POSITION and NORMAL, nodes without
    /// transforms, a material of factors only, no images), else tinygltf. What read_gltf() does.
    Auto,
    /// The direct reader only: an Error saying so for a file outside its subset (tests).
    Direct,
    /// tinygltf only (tests compare the two).
    Tinygltf,
};

/// read_gltf() into `out`, reusing the capacity of its arrays (a repeated read of one size, as in
/// a benchmark, touches no fresh memory); both readers give the same ModelData. On an Error,
/// `out` is unspecified.
[[nodiscard]] Status read_gltf_into(const std::filesystem::path& path, ModelData& out,
                                    GltfReader reader = GltfReader::Auto);

/// A model file with its materials, by extension: read_obj for .obj, read_gltf for .gltf/.glb,
/// read_model (one part, the default material) for anything else.
[[nodiscard]] Result<ModelData> read_model_data(const std::filesystem::path& path);

} // namespace orrery::geometry
