#pragma once
// A linear pass over scene text before tinyxml2 sees it. tinyxml2's attribute handling is
// quadratic in the attributes of one element (200 000 attributes took over 20 s), its DOM grows
// with the element count, and it turns character references such as `&#0;` into bytes that cut
// or corrupt a value silently. This pass bounds the first two (the limits in scene.hpp) and
// refuses what XML 1.0 does not allow: raw control characters and references to them.

#include <optional>
#include <string>
#include <string_view>

namespace orrery::scene::detail {

struct TextProblem {
    int line = 0;
    std::string message;
};

/// The first problem of `text` (a whole scene file), or nothing.
[[nodiscard]] std::optional<TextProblem> check_xml_bounds(std::string_view text);

} // namespace orrery::scene::detail
