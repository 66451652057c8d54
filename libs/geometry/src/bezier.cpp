#include <orrery/geometry/bezier.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "detail.hpp"
#include "text.hpp"

namespace orrery::geometry {

namespace {

// Splits a comma-separated line into its trimmed fields.
template <std::size_t N>
std::optional<std::string> split_fields(std::string_view line, std::array<std::string_view, N>& out,
                                        std::size_t& count) {
    count = 0;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        const std::string_view field = text::trim(
            line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
        if (count == N) {
            return "expected " + std::to_string(N) + " comma-separated values, got more";
        }
        out[count++] = field;
        if (comma == std::string_view::npos) {
            break;
        }
        start = comma + 1;
    }
    if (count != N) {
        return "expected " + std::to_string(N) + " comma-separated values, got " +
               std::to_string(count);
    }
    return std::nullopt;
}

Error at(const std::string& file, int line, std::string message) {
    return Error{file, line, std::move(message)};
}

// Reads a line holding one count; `what` names it in errors.
std::optional<Error> read_count(text::Lines& lines, const std::string& file, const char* what,
                                std::uint64_t& out) {
    const auto line = lines.next();
    if (!line) {
        return at(file, lines.line() + 1,
                  std::string("unexpected end of file, expected the ") + what);
    }
    if (auto err = text::parse_uint(text::trim(*line), out)) {
        return at(file, lines.line(), std::string("bad ") + what + ": " + *err);
    }
    return std::nullopt;
}

} // namespace

Result<PatchSet> parse_patches(std::string_view content, const std::string& file) {
    text::Lines lines(content);
    PatchSet set;
    std::uint64_t patch_count = 0;
    if (auto err = read_count(lines, file, "patch count", patch_count)) {
        return *err;
    }
    if (patch_count == 0) {
        return at(file, lines.line(),
                  "the patch count is 0: a patch file needs at least one patch");
    }
    // Memory grows with what the file really holds (a patch line needs at least 32 bytes), so a
    // huge count in a short file ends in an error at the line where the file runs out.
    set.patches.reserve(static_cast<std::size_t>(
        std::min<std::uint64_t>(patch_count, lines.remaining_bytes() / 32 + 1)));
    std::vector<int> patch_lines;
    for (std::uint64_t p = 0; p < patch_count; ++p) {
        const auto line = lines.next();
        if (!line) {
            return at(file, lines.line() + 1,
                      "unexpected end of file, expected patch " + std::to_string(p + 1) + " of " +
                          std::to_string(patch_count));
        }
        patch_lines.push_back(lines.line());
        set.patches.emplace_back();
        std::array<std::string_view, 16> fields;
        std::size_t n = 0;
        if (auto err = split_fields(*line, fields, n)) {
            return at(file, lines.line(), "patch " + std::to_string(p + 1) + ": " + *err);
        }
        for (std::size_t k = 0; k < 16; ++k) {
            std::uint64_t index = 0;
            if (auto err = text::parse_uint(fields[k], index)) {
                return at(file, lines.line(), "patch " + std::to_string(p + 1) + ": " + *err);
            }
            if (index > std::numeric_limits<std::uint32_t>::max()) {
                return at(file, lines.line(),
                          "patch " + std::to_string(p + 1) + ": index " + std::to_string(index) +
                              " is too large");
            }
            set.patches.back()[k] = static_cast<std::uint32_t>(index);
        }
    }
    std::uint64_t point_count = 0;
    if (auto err = read_count(lines, file, "control point count", point_count)) {
        return *err;
    }
    set.points.reserve(static_cast<std::size_t>(
        std::min<std::uint64_t>(point_count, lines.remaining_bytes() / 6 + 1)));
    for (std::uint64_t i = 0; i < point_count; ++i) {
        const auto line = lines.next();
        if (!line) {
            return at(file, lines.line() + 1,
                      "unexpected end of file, expected control point " + std::to_string(i + 1) +
                          " of " + std::to_string(point_count));
        }
        glm::vec3& point = set.points.emplace_back();
        std::array<std::string_view, 3> fields;
        std::size_t n = 0;
        if (auto err = split_fields(*line, fields, n)) {
            return at(file, lines.line(), "control point " + std::to_string(i + 1) + ": " + *err);
        }
        for (int c = 0; c < 3; ++c) {
            if (auto err = text::parse_float(fields[static_cast<std::size_t>(c)], point[c])) {
                return at(file, lines.line(),
                          "control point " + std::to_string(i + 1) + ": " + *err);
            }
        }
    }
    if (!lines.rest_is_blank()) {
        return at(file, lines.line() + 1,
                  "unexpected text after the last control point (the counts say " +
                      std::to_string(point_count) + " points)");
    }
    for (std::size_t p = 0; p < set.patches.size(); ++p) {
        for (std::uint32_t index : set.patches[p]) {
            if (index >= point_count) {
                return at(file, patch_lines[p],
                          "patch " + std::to_string(p + 1) + ": control point index " +
                              std::to_string(index) + " is out of range (the file has " +
                              std::to_string(point_count) + " points)");
            }
        }
    }
    return set;
}

Result<PatchSet> read_patches(const std::filesystem::path& path) {
    std::string content;
    if (Status s = read_text_file(path, content, max_patch_file_bytes); !s) {
        return s.error();
    }
    return parse_patches(content, path.string());
}

} // namespace orrery::geometry
