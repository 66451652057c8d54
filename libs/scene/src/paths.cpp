#include <orrery/scene/scene.hpp>

#include <fmt/format.h>

#include <algorithm>

#include "text.hpp"

namespace orrery::scene {

Result<std::filesystem::path> resolve_scene_path(std::string_view written,
                                                 const std::filesystem::path& scene_folder) {
    const std::string_view trimmed = detail::trim(written);
    if (trimmed.empty()) {
        return Error{"", 0, "the file name is empty"};
    }
    if (trimmed.size() > max_scene_path_bytes) {
        return Error{"", 0,
                     fmt::format("path {} is {} bytes long, more than the {} a path may have",
                                 detail::quote_path(trimmed), detail::grouped(trimmed.size()),
                                 max_scene_path_bytes)};
    }
    std::string text(trimmed);
    // Windows-authored scenes write `\`; on every platform Orrery reads it as a separator.
    std::replace(text.begin(), text.end(), '\\', '/');
    const bool drive = text.size() >= 2 && text[1] == ':' &&
                       ((text[0] >= 'A' && text[0] <= 'Z') || (text[0] >= 'a' && text[0] <= 'z'));
    if (text.front() == '/' || drive) {
        return Error{"", 0,
                     "absolute path " + detail::quote_path(text) +
                         " is not allowed: write it relative to the scene's folder"};
    }
    // Lexical containment: `..` may undo a folder named before it, never climb above the scene's
    // folder, so a scene folder can be moved or shared as a unit.
    int depth = 0;
    const std::filesystem::path relative(text);
    for (const auto& part : relative) {
        const std::string s = part.string();
        if (s == "..") {
            if (--depth < 0) {
                return Error{"", 0,
                             "path " + detail::quote_path(text) +
                                 " leaves the scene's folder through '..': Orrery reads only "
                                 "files in the scene's folder and below it"};
            }
        } else if (!s.empty() && s != ".") {
            ++depth;
        }
    }
    if (depth == 0) {
        return Error{"", 0,
                     "path " + detail::quote_path(text) + " names the scene's folder, not a file"};
    }
    return (scene_folder / relative).lexically_normal();
}

} // namespace orrery::scene
