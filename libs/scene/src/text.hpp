#pragma once
// Private helpers for reading attribute values and names: locale-independent numbers, ASCII
// case-insensitive comparison, did-you-mean suggestions.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace orrery::scene::detail {

[[nodiscard]] bool iequals(std::string_view a, std::string_view b) noexcept;
[[nodiscard]] std::string to_lower(std::string_view s);
[[nodiscard]] std::string_view trim(std::string_view s) noexcept;

/// 'name' and <name>, for messages.
[[nodiscard]] inline std::string quote(std::string_view s) {
    return "'" + std::string(s) + "'";
}
[[nodiscard]] inline std::string tag(std::string_view s) {
    return "<" + std::string(s) + ">";
}

enum class NumberStatus { Ok, Empty, Invalid, NonFinite, OutOfRange };

/// A decimal number (optional sign, optional exponent, surrounding whitespace allowed) that fits
/// a finite float. Never depends on the C locale.
[[nodiscard]] NumberStatus parse_float(std::string_view text, float& out) noexcept;
/// A decimal integer that fits an int.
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
