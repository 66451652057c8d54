#pragma once
// Private: what the OBJ text parser hands to read_obj besides the model.

#include <string>
#include <string_view>
#include <vector>

#include <orrery/geometry/model.hpp>

namespace orrery::geometry::detail {

/// A statement's argument text as written, and its line.
struct ObjStatement {
    std::string text;
    int line = 0;
};

/// An OBJ parsed without opening anything.
struct ObjParse {
    ModelData model;                   ///< materials named by usemtl only, defaults otherwise
    std::vector<ObjStatement> mtllibs; ///< every `mtllib`, in order
    std::vector<int> material_lines;   ///< per model.materials entry: line of its first usemtl
};

/// Parses OBJ text (docs/formats.md); `file` labels errors and warnings.
Result<ObjParse> parse_obj_text(std::string_view text, const std::string& file);

/// Appends warnings up to a cap, so a file with a million odd faces cannot flood the caller.
void add_warning(std::vector<Error>& warnings, Error warning);

} // namespace orrery::geometry::detail
