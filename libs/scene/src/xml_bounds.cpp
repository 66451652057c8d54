#include "xml_bounds.hpp"

#include <algorithm>
#include <cstdint>

#include <fmt/format.h>

#include <orrery/scene/scene.hpp>

#include "text.hpp"

namespace orrery::scene::detail {

namespace {

// XML 1.0's Char production: what a character reference may name.
bool is_xml_char(std::uint32_t c) noexcept {
    return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
           (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

bool is_control(char c) noexcept {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 && c != '\t' && c != '\n' && c != '\r';
}

bool is_hex(char c) noexcept {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

class Scanner {
public:
    explicit Scanner(std::string_view text) : text_(text) {}

    std::optional<TextProblem> run() {
        while (i_ < text_.size()) {
            if (text_[i_] != '<') {
                if (auto p = text_char()) {
                    return p;
                }
                continue;
            }
            std::optional<TextProblem> p;
            if (starts("<!--")) {
                p = skip_to("-->");
            } else if (starts("<![CDATA[")) {
                p = skip_to("]]>");
            } else if (starts("<?")) {
                p = skip_to("?>");
            } else if (starts("<!") || starts("</")) {
                p = skip_to(">");
            } else {
                p = start_tag();
            }
            if (p) {
                return p;
            }
        }
        return std::nullopt;
    }

private:
    [[nodiscard]] bool starts(std::string_view s) const { return text_.substr(i_, s.size()) == s; }

    // Consumes text_[i_], which is not markup: checks control characters and references.
    std::optional<TextProblem> text_char() {
        const char c = text_[i_];
        if (is_control(c)) {
            return TextProblem{line_, fmt::format("a control character (byte 0x{:02X}) is not "
                                                  "allowed in XML",
                                                  static_cast<unsigned char>(c))};
        }
        if (c == '&' && i_ + 1 < text_.size() && text_[i_ + 1] == '#') {
            return reference();
        }
        if (c == '\n') {
            ++line_;
        }
        ++i_;
        return std::nullopt;
    }

    // `&#digits;` or `&#xhex;` naming an XML character. tinyxml2 would turn `&#0;` into a NUL
    // that ends the value, `&#;` into nothing, `&#xD800;` into invalid UTF-8.
    std::optional<TextProblem> reference() {
        const std::size_t start = i_;
        std::size_t k = i_ + 2;
        const bool hex = k < text_.size() && text_[k] == 'x';
        k += hex ? 1 : 0;
        std::uint64_t value = 0;
        const std::size_t digits = k;
        while (k < text_.size() &&
               (hex ? is_hex(text_[k]) : (text_[k] >= '0' && text_[k] <= '9'))) {
            const char d = text_[k];
            const unsigned v = d <= '9' ? static_cast<unsigned>(d - '0')
                                        : static_cast<unsigned>((d | 0x20) - 'a' + 10);
            value = std::min<std::uint64_t>(value * (hex ? 16 : 10) + v, 0xFFFFFFFFull);
            ++k;
        }
        const bool closed = k < text_.size() && text_[k] == ';';
        const std::string_view written = text_.substr(start, closed ? k + 1 - start : k - start);
        if (k == digits || !closed) {
            return TextProblem{line_, "malformed character reference " + quote(written) +
                                          " (expected &#DIGITS; or &#xHEX;)"};
        }
        if (!is_xml_char(static_cast<std::uint32_t>(value))) {
            return TextProblem{line_, "character reference " + quote(written) +
                                          " names a character XML does not allow (it would cut "
                                          "or corrupt the text)"};
        }
        i_ = k + 1;
        return std::nullopt;
    }

    std::optional<TextProblem> skip_to(std::string_view end) {
        const std::size_t stop = text_.find(end, i_);
        const std::size_t to = stop == std::string_view::npos ? text_.size() : stop + end.size();
        for (; i_ < to; ++i_) {
            if (is_control(text_[i_])) {
                return TextProblem{line_, fmt::format("a control character (byte 0x{:02X}) is "
                                                      "not allowed in XML",
                                                      static_cast<unsigned char>(text_[i_]))};
            }
            if (text_[i_] == '\n') {
                ++line_;
            }
        }
        return std::nullopt;
    }

    // From '<' to the '>' outside quotes: counts the element and its attributes (each '=' outside
    // a quoted value), and checks the values like text.
    std::optional<TextProblem> start_tag() {
        const int line = line_;
        if (++elements_ > max_scene_elements) {
            return TextProblem{line, "the file has more than " + grouped(max_scene_elements) +
                                         " elements, the limit for a scene file"};
        }
        ++i_;
        const std::size_t name_start = i_;
        while (i_ < text_.size() && text_[i_] != ' ' && text_[i_] != '\t' && text_[i_] != '\n' &&
               text_[i_] != '\r' && text_[i_] != '/' && text_[i_] != '>') {
            ++i_;
        }
        const std::string_view name = text_.substr(name_start, i_ - name_start);
        std::size_t attributes = 0;
        char quote_char = 0;
        while (i_ < text_.size()) {
            const char c = text_[i_];
            if (quote_char != 0) {
                if (c == quote_char) {
                    quote_char = 0;
                } else {
                    if (auto p = text_char()) {
                        return p;
                    }
                    continue;
                }
            } else if (c == '"' || c == '\'') {
                quote_char = c;
            } else if (c == '>') {
                ++i_;
                return std::nullopt;
            } else if (c == '=') {
                if (++attributes > max_attributes_per_element) {
                    return TextProblem{
                        line,
                        fmt::format("{} has more than {} attributes, the limit for one element",
                                    tag(name), max_attributes_per_element)};
                }
            } else if (is_control(c)) {
                return text_char();
            } else if (c == '\n') {
                ++line_;
            }
            ++i_;
        }
        return std::nullopt;
    }

    std::string_view text_;
    std::size_t i_ = 0;
    int line_ = 1;
    std::uint64_t elements_ = 0;
};

} // namespace

std::optional<TextProblem> check_xml_bounds(std::string_view text) {
    return Scanner(text).run();
}

} // namespace orrery::scene::detail
