#pragma once
// Model files: the generator's output and the engine's input.
//
// Formats, chosen by the file extension (any case), all specified in docs/formats.md:
//  - `.obj`: Wavefront OBJ, read and written; written as `v`, `vt`, `vn` and `f v/vt/vn` with
//    1-based indices. (The OBJ reader with materials is in <orrery/geometry/model.hpp>.)
//  - `.glb` and `.gltf`: glTF 2.0, written here (one mesh, one node, one default material; a .gltf
//    embeds its buffer as a base64 data URI, so it is one file); read by read_gltf in
//    <orrery/geometry/model.hpp>, not by read_model.
//  - anything else, normally `.3d`: Orrery's own text format, versioned, exact float round trip
//    (shortest representation with std::to_chars).
// Readers report every malformed input as `file:line: what is wrong`.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/result.hpp>

namespace orrery::geometry {

/// A model file format.
enum class ModelFormat {
    Orrery3d, ///< Orrery's .3d text (any extension not listed below)
    Obj,      ///< .obj
    Gltf,     ///< .gltf (JSON, buffer embedded as a data URI)
    Glb,      ///< .glb (binary glTF)
};

/// The format read_model and write_model use for `path`, from its extension (any case).
[[nodiscard]] ModelFormat model_format(const std::filesystem::path& path);

/// The largest model file (.3d or .obj) the readers accept and the writers write: 4 GiB.
inline constexpr std::uint64_t max_model_file_bytes = std::uint64_t{4} << 30;

/// Reads a model file: OBJ (the mesh only: mtllib is not opened, materials are not read; see
/// read_obj in <orrery/geometry/model.hpp>) or .3d. A .gltf/.glb path is an Error (not read here).
/// Only regular files of at most max_model_file_bytes are read (read_text_file() in
/// input_text.hpp).
[[nodiscard]] orrery::Result<MeshData> read_model(const std::filesystem::path& path);

/// Writes `mesh` in the format of `path` (model_format), glTF named after the file's stem.
/// Atomic: the bytes go to a temporary file in the same folder which is then renamed over `path`;
/// on failure nothing is left behind and an existing `path` is untouched. A mesh that
/// validate(mesh) refuses, or (glTF) one without triangles, with a non-finite value or too large
/// for a GLB's 32-bit sizes, is an Error naming `path` and nothing is written. A text larger than
/// max_model_file_bytes, which no reader would accept, is an Error too.
[[nodiscard]] orrery::Status write_model(const MeshData& mesh, const std::filesystem::path& path);

/// The .3d text of `mesh` (what write_model writes for a .3d path).
[[nodiscard]] std::string format_3d(const MeshData& mesh);
/// Parses .3d text; `file_name` only labels errors.
[[nodiscard]] orrery::Result<MeshData> parse_3d(std::string_view text,
                                                const std::string& file_name);

/// The OBJ text of `mesh` (tangents are not stored in OBJ).
[[nodiscard]] std::string format_obj(const MeshData& mesh);
/// Parses OBJ text into its mesh, the mesh of parse_obj_model (<orrery/geometry/model.hpp>):
/// triangles ordered by material, polygons of any size (convex: fanned, concave: ear-clipped),
/// relative indices, `\` continuation lines; a corner without `vn` gets the angle-weighted
/// normal of its smoothing group, one without `vt` uv (0, 0). docs/formats.md has the rule.
[[nodiscard]] orrery::Result<MeshData> parse_obj(std::string_view text,
                                                 const std::string& file_name);

/// What the glTF writers put in the file besides the mesh.
struct GltfOptions {
    std::string name = "mesh";        ///< the node's and the mesh's name (any UTF-8)
    std::string generator = "Orrery"; ///< asset.generator
};

/// The GLB (binary glTF 2.0) bytes of `mesh`: a 12-byte header, a JSON chunk (padded with spaces
/// to 4 bytes) and a BIN chunk (padded with zeros) holding, each in its own 4-byte aligned buffer
/// view, POSITION, NORMAL, TEXCOORD_0 (v flipped: glTF's uv origin is the image's top-left),
/// TANGENT when the mesh has tangents, and the indices (unsigned short when there are at most
/// 65535 vertices, else unsigned int). Every accessor has exact min/max.
/// Precondition: the mesh is writable as glTF (see write_model), else PreconditionError.
[[nodiscard]] std::string format_glb(const MeshData& mesh, const GltfOptions& options = {});
/// The same glTF as format_glb as JSON text, the buffer embedded as a base64 data URI.
[[nodiscard]] std::string format_gltf(const MeshData& mesh, const GltfOptions& options = {});

/// Whether `path` is written and read as OBJ (its extension is .obj, any case).
[[nodiscard]] bool is_obj_path(const std::filesystem::path& path);

} // namespace orrery::geometry
