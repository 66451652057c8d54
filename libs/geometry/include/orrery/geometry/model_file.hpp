#pragma once
// Model files: the generator's output and the engine's input.
//
// Two formats, chosen by the file extension:
//  - `.obj` (case-insensitive): Wavefront OBJ, triangles or polygons (fan-triangulated) with
//    v / vt / vn; written as `v`, `vt`, `vn` and `f v/vt/vn` with 1-based indices.
//  - anything else, normally `.3d`: Orrery's own text format, versioned, exact float round trip
//    (shortest representation with std::to_chars). Specified in docs/formats.md.
// Readers report every malformed input as `file:line: what is wrong`.

#include <filesystem>
#include <string>
#include <string_view>

#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/result.hpp>

namespace orrery::geometry {

/// Reads a model file: OBJ when the extension is .obj, the .3d format otherwise.
[[nodiscard]] orrery::Result<MeshData> read_model(const std::filesystem::path& path);

/// Writes `mesh` as OBJ when the extension is .obj, as .3d otherwise. Atomic: the bytes go to a
/// temporary file in the same folder which is then renamed over `path`; on failure nothing is
/// left behind and an existing `path` is untouched. Precondition: validate(mesh) passes (else
/// an Error naming `path` is returned and nothing is written).
[[nodiscard]] orrery::Status write_model(const MeshData& mesh, const std::filesystem::path& path);

/// The .3d text of `mesh` (what write_model writes for a .3d path).
[[nodiscard]] std::string format_3d(const MeshData& mesh);
/// Parses .3d text; `file_name` only labels errors.
[[nodiscard]] orrery::Result<MeshData> parse_3d(std::string_view text,
                                                const std::string& file_name);

/// The OBJ text of `mesh` (tangents are not stored in OBJ).
[[nodiscard]] std::string format_obj(const MeshData& mesh);
/// Parses OBJ text. Supported: `v x y z [w]`, `vt u [v [w]]`, `vn x y z`, `f` with `a`, `a/b`,
/// `a//c` or `a/b/c` corners (negative = relative), 3 or more corners (fan-triangulated);
/// `o g s usemtl mtllib l p` and `#` comments are ignored. A corner without `vn` gets the
/// normalised area-weighted sum of the normals of the faces that use that position; a corner
/// without `vt` gets uv (0, 0). Identical corners share one vertex.
[[nodiscard]] orrery::Result<MeshData> parse_obj(std::string_view text,
                                                 const std::string& file_name);

/// Whether `path` is written and read as OBJ (its extension is .obj, any case).
[[nodiscard]] bool is_obj_path(const std::filesystem::path& path);

} // namespace orrery::geometry
