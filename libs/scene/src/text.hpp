#pragma once
// Private helpers for reading attribute values and names: the readers' shared number rule and
// message quoting (<orrery/geometry/input_text.hpp>), ASCII case-insensitive comparison,
// did-you-mean suggestions.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <orrery/geometry/input_text.hpp>

namespace orrery::scene::detail {

[[nodiscard]] bool iequals(std::string_view a, std::string_view b) noexcept;
[[nodiscard]] std::string to_lower(std::string_view s);
[[nodiscard]] std::string_view trim(std::string_view s) noexcept;

/// 'name' and <name>, for messages: escaped and clipped like all input shown in a message.
[[nodiscard]] inline std::string quote(std::string_view s) {
    return geometry::quoted(s);
}
[[nodiscard]] inline std::string tag(std::string_view s) {
    return "<" + geometry::printable(s) + ">";
}
/// A file name or path from the input, for messages (longer than a token, both ends kept).
[[nodiscard]] inline std::string quote_path(std::string_view s) {
    return geometry::quoted(s, geometry::shown_path_chars, geometry::Clip::Middle);
}
[[nodiscard]] inline std::string show_path(std::string_view s) {
    return geometry::printable(s, geometry::shown_path_chars, geometry::Clip::Middle);
}

/// `1 000 000`: digits in groups of three, as the documentation writes counts.
[[nodiscard]] std::string grouped(std::uint64_t n);

using geometry::NumberStatus;

/// The number rule of every reader (geometry::parse_number()), with the whitespace XML allows
/// around a value.
[[nodiscard]] NumberStatus parse_float(std::string_view text, float& out) noexcept;
/// A decimal integer that fits an int (an optional single sign, digits only).
[[nodiscard]] NumberStatus parse_int(std::string_view text, int& out) noexcept;
/// `true` or `false`, any case.
[[nodiscard]] std::optional<bool> parse_bool(std::string_view text) noexcept;

/// The closest of `candidates` to `word` when it is close enough to be a likely typo
/// (edit distance ≤ 2 and less than half the longer name), else empty.
[[nodiscard]] std::optional<std::string_view>
closest_name(std::string_view word, std::span<const std::string_view> candidates);

/// `a, b or c` (with the given quote characters around each name).
[[nodiscard]] std::string list_names(std::span<const std::string_view> names, std::string_view open,
                                     std::string_view close);

} // namespace orrery::scene::detail
