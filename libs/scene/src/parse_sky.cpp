// <skybox>: the dialect's one extension for the sky (docs/scene-format.md, "Extensions").
#include "parser.hpp"

#include <algorithm>
#include <array>
#include <system_error>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "text.hpp"

namespace orrery::scene::detail {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

namespace {

// The cube faces in GL's order: +X, -X, +Y, -Y, +Z, -Z.
constexpr std::array<std::string_view, 6> face_names{"right",  "left",  "top",
                                                     "bottom", "front", "back"};

} // namespace

std::optional<FileEntry> Parser::other_file(const XMLAttribute* file, std::string_view kind) {
    const int line = file->GetLineNum();
    auto resolved = resolve_scene_path(file->Value(), folder_);
    if (!resolved) {
        fail(line, fmt::format("{}: {}", kind, resolved.error().message));
        return std::nullopt;
    }
    std::string written(trim(file->Value()));
    std::replace(written.begin(), written.end(), '\\', '/');
    std::error_code ec;
    const auto status = std::filesystem::status(*resolved, ec);
    if (!std::filesystem::exists(status)) {
        fail(line, fmt::format("{} {} not found (looked for {})", kind, quote_path(written),
                               show_path(resolved->string())));
        return std::nullopt;
    }
    if (!std::filesystem::is_regular_file(status)) {
        fail(line, fmt::format("{} {} is not a regular file ({})", kind, quote_path(written),
                               show_path(resolved->string())));
        return std::nullopt;
    }
    return FileEntry{*resolved, written, line};
}

void Parser::parse_skybox(const XMLElement* e) {
    check_attributes(e, {"file", "right", "left", "top", "bottom", "front", "back"});
    no_children(e);
    Skybox sky;
    sky.line = e->GetLineNum();
    const XMLAttribute* file = find(e, "file");
    std::vector<std::string_view> faces_given;
    std::vector<std::string_view> faces_missing;
    for (const std::string_view face : face_names) {
        (has(e, face) ? faces_given : faces_missing).push_back(face);
    }
    if (file != nullptr && !faces_given.empty()) {
        fail(e, fmt::format("<skybox> takes either 'file' (one equirectangular image) or the six "
                            "cube faces, not both (it has 'file' and '{}')",
                            faces_given.front()));
        return;
    }
    if (file == nullptr && faces_given.empty()) {
        fail(e, "<skybox> needs 'file' (one equirectangular image) or the six cube faces 'right "
                "left top bottom front back'");
        return;
    }
    bool valid = true;
    if (file != nullptr) {
        auto image = other_file(file, "skybox image");
        valid = image.has_value();
        if (image) {
            sky.images.push_back(std::move(*image));
        }
    } else {
        if (!faces_missing.empty()) {
            std::string missing;
            for (const std::string_view face : faces_missing) {
                missing += (missing.empty() ? "'" : ", '") + std::string(face) + "'";
            }
            fail(e, fmt::format("<skybox> with cube faces needs all six; missing {}", missing));
            return;
        }
        for (const std::string_view face : face_names) {
            auto image = other_file(find(e, face), fmt::format("skybox face '{}'", face));
            valid &= image.has_value();
            if (image) {
                sky.images.push_back(std::move(*image));
            }
        }
    }
    if (valid) {
        scene_.skybox = std::move(sky);
    }
}

} // namespace orrery::scene::detail
