#pragma once
// Private text-parsing helpers for the file readers: a line cursor that tolerates CRLF and a
// missing final newline, tokens, and the shared rules of <orrery/geometry/input_text.hpp> (the
// number rule, quoting input in messages) phrased for the model readers' messages.

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include <orrery/geometry/input_text.hpp>
#include <orrery/geometry/result.hpp>

namespace orrery::geometry::text {

/// A token for error messages: quoted(), or "end of line" when it is empty.
std::string quote(std::string_view token);

constexpr bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

constexpr std::string_view trim(std::string_view s) {
    while (!s.empty() && (is_blank(s.front()) || s.front() == '\r')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (is_blank(s.back()) || s.back() == '\r')) {
        s.remove_suffix(1);
    }
    return s;
}

/// Walks the lines of a text: next() yields each line without its LF or CRLF ending.
class Lines {
public:
    explicit Lines(std::string_view text) : text_(text) {}
    /// The next line, or nullopt at the end of the text. A final newline does not start a line.
    std::optional<std::string_view> next() {
        if (pos_ >= text_.size()) {
            return std::nullopt;
        }
        const std::size_t end = text_.find('\n', pos_);
        const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
        std::string_view line = text_.substr(pos_, stop - pos_);
        pos_ = end == std::string_view::npos ? text_.size() : end + 1;
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        ++line_;
        return line;
    }
    /// 1-based number of the line next() returned last.
    [[nodiscard]] int line() const noexcept { return line_; }
    /// Whether only whitespace remains.
    [[nodiscard]] bool rest_is_blank() const {
        for (std::size_t i = pos_; i < text_.size(); ++i) {
            const char c = text_[i];
            if (!is_blank(c) && c != '\r' && c != '\n') {
                return false;
            }
        }
        return true;
    }
    [[nodiscard]] std::size_t remaining_bytes() const noexcept { return text_.size() - pos_; }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 0;
};

/// Splits off the next token of `s` separated by blanks; empty at the end.
inline std::string_view next_word(std::string_view& s) {
    std::size_t i = 0;
    while (i < s.size() && is_blank(s[i])) {
        ++i;
    }
    std::size_t j = i;
    while (j < s.size() && !is_blank(s[j])) {
        ++j;
    }
    const std::string_view word = s.substr(i, j - i);
    s.remove_prefix(j);
    return word;
}

/// The whole token as a float under the number rule (parse_number()), or an explanation.
inline std::optional<std::string> parse_float(std::string_view token, float& out) {
    switch (parse_number(token, out)) {
    case NumberStatus::Ok:
        return std::nullopt;
    case NumberStatus::Empty:
        return std::string("expected a number, got end of line");
    case NumberStatus::Invalid:
        return "expected a number, got " + quote(token);
    case NumberStatus::NonFinite:
        return "number " + quote(token) + " is not finite";
    case NumberStatus::OutOfRange:
        return "number " + quote(token) + " is out of the float range";
    }
    return "expected a number, got " + quote(token);
}

/// The whole token as an unsigned 64-bit integer (decimal digits only), or an explanation.
inline std::optional<std::string> parse_uint(std::string_view token, std::uint64_t& out) {
    if (token.empty()) {
        return std::string("expected a whole number, got end of line");
    }
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), out);
    if (ec == std::errc::result_out_of_range) {
        return "whole number " + quote(token) + " is too large";
    }
    if (ec != std::errc() || ptr != token.data() + token.size() || token.front() == '-') {
        return "expected a whole number, got " + quote(token);
    }
    return std::nullopt;
}

} // namespace orrery::geometry::text
