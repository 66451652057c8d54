#include "text.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <vector>

#include <orrery/scene/scene.hpp>

namespace orrery::scene::detail {

namespace {
char lower_char(char c) noexcept {
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}
bool is_space(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}
} // namespace

bool iequals(std::string_view a, std::string_view b) noexcept {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (lower_char(a[i]) != lower_char(b[i])) {
            return false;
        }
    }
    return true;
}

std::string to_lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        c = lower_char(c);
    }
    return out;
}

std::string_view trim(std::string_view s) noexcept {
    while (!s.empty() && is_space(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && is_space(s.back())) {
        s.remove_suffix(1);
    }
    return s;
}

NumberStatus parse_float(std::string_view text, float& out) noexcept {
    return geometry::parse_number(trim(text), out);
}

NumberStatus parse_int(std::string_view text, int& out) noexcept {
    text = trim(text);
    if (text.empty()) {
        return NumberStatus::Empty;
    }
    if (text.front() == '+') {
        text.remove_prefix(1);
        if (text.empty() || text.front() == '-' || text.front() == '+') {
            return NumberStatus::Invalid;
        }
    }
    int value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value, 10);
    if (ec == std::errc::result_out_of_range) {
        return NumberStatus::OutOfRange;
    }
    if (ec != std::errc() || ptr != text.data() + text.size()) {
        return NumberStatus::Invalid;
    }
    out = value;
    return NumberStatus::Ok;
}

std::string grouped(std::uint64_t n) {
    std::string digits = std::to_string(n);
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) {
            out += ' ';
        }
        out += digits[i];
    }
    return out;
}

std::optional<bool> parse_bool(std::string_view text) noexcept {
    text = trim(text);
    if (iequals(text, "true")) {
        return true;
    }
    if (iequals(text, "false")) {
        return false;
    }
    return std::nullopt;
}

std::optional<std::string_view> closest_name(std::string_view word,
                                             std::span<const std::string_view> candidates) {
    std::optional<std::string_view> best;
    std::size_t best_distance = std::numeric_limits<std::size_t>::max();
    for (std::string_view c : candidates) {
        // The distance is at least the difference in length: a long word is never close, and
        // its distance is not worth computing (a 10 MB element name took half a minute).
        if (std::max(word.size(), c.size()) - std::min(word.size(), c.size()) > 2) {
            continue;
        }
        const std::size_t d = edit_distance(word, c);
        const std::size_t longer = std::max(word.size(), c.size());
        if (d <= 2 && 2 * d < longer && d < best_distance) {
            best = c;
            best_distance = d;
        }
    }
    return best;
}

std::string list_names(std::span<const std::string_view> names, std::string_view open,
                       std::string_view close) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) {
            out += (i + 1 == names.size()) ? " or " : ", ";
        }
        out += open;
        out += names[i];
        out += close;
    }
    return out;
}

} // namespace orrery::scene::detail

namespace orrery::scene {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            const bool same = detail::iequals(a.substr(i - 1, 1), b.substr(j - 1, 1));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0U : 1U)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

} // namespace orrery::scene
