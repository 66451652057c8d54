// The parser's reporting and attribute helpers: names, numbers, colours, did-you-mean.
#include "parser.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <tinyxml2.h>

#include "text.hpp"

namespace orrery::scene::detail {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

Parser::Parser(std::string source_name, std::filesystem::path folder)
    : source_(std::move(source_name)), folder_(std::move(folder)) {}

void Parser::fail(int line, std::string message) {
    const std::uint64_t order = found_++;
    if (errors_.size() < max_reported_errors) {
        errors_.push_back(Problem{Error{source_, line, std::move(message)}, order});
        return;
    }
    // Full: the new problem replaces the last kept one (largest line, latest found) when it comes
    // earlier in the file. A later-found problem never wins a tie on the line.
    const auto last =
        std::max_element(errors_.begin(), errors_.end(), [](const auto& a, const auto& b) {
            return a.error.line != b.error.line ? a.error.line < b.error.line : a.order < b.order;
        });
    if (line < last->error.line) {
        *last = Problem{Error{source_, line, std::move(message)}, order};
    }
}

bool Parser::keeps(int line) const noexcept {
    if (errors_.size() < max_reported_errors) {
        return true;
    }
    return std::any_of(errors_.begin(), errors_.end(),
                       [&](const Problem& p) { return line < p.error.line; });
}

LoadReport Parser::finish() {
    std::sort(errors_.begin(), errors_.end(), [](const Problem& a, const Problem& b) {
        return a.error.line != b.error.line ? a.error.line < b.error.line : a.order < b.order;
    });
    LoadReport report;
    for (Problem& p : errors_) {
        report.errors.push_back(std::move(p.error));
    }
    if (found_ > errors_.size()) {
        report.errors.push_back(Error{
            source_, 0, fmt::format("... and {} more errors", grouped(found_ - errors_.size()))});
    }
    if (report.errors.empty()) {
        report.scene = std::move(scene_);
    }
    return report;
}

void Parser::fail(const XMLElement* e, std::string message) {
    fail(e->GetLineNum(), std::move(message));
}

const XMLAttribute* Parser::find(const XMLElement* e, std::string_view name) {
    for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        if (iequals(a->Name(), name)) {
            return a;
        }
    }
    return nullptr;
}

bool Parser::check_attributes(const XMLElement* e, Names allowed) {
    // Linear in the attributes: each known name has a slot holding its first occurrence, so a
    // case-insensitive repeat is found without comparing every pair (quadratic, and the bounds
    // pass allows max_attributes_per_element).
    constexpr std::size_t most_names = 16;
    const XMLAttribute* first[most_names] = {};
    bool clean = true;
    for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        const std::string_view name = a->Name();
        const auto known = std::find_if(allowed.begin(), allowed.end(),
                                        [&](std::string_view n) { return iequals(n, name); });
        const auto slot = static_cast<std::size_t>(known - allowed.begin());
        if (known != allowed.end()) {
            if (slot >= most_names) { // no element of the dialect has that many names
                continue;
            }
            if (const XMLAttribute* b = first[slot]) {
                fail(a->GetLineNum(), "attribute " + quote(name) + " of " + tag(e->Name()) +
                                          " repeats " + quote(b->Name()) +
                                          " (names are case-insensitive)");
                clean = false;
            } else {
                first[slot] = a;
            }
            continue;
        }
        clean = false;
        if (!keeps(a->GetLineNum())) {
            fail(a->GetLineNum(), {});
            continue;
        }
        const std::span<const std::string_view> names(allowed.begin(), allowed.size());
        std::string message = "unknown attribute " + quote(name) + " on " + tag(e->Name());
        if (const auto close = closest_name(name, names)) {
            message += "; did you mean " + quote(*close) + "?";
        } else if (names.empty()) {
            message += " (it takes no attributes)";
        } else {
            message += " (expected " + list_names(names, "'", "'") + ")";
        }
        fail(a->GetLineNum(), std::move(message));
    }
    return clean;
}

void Parser::no_children(const XMLElement* e) {
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        fail(c, "unexpected element " + tag(c->Name()) + " inside " + tag(e->Name()) +
                    " (it takes no child elements)");
    }
}

void Parser::unknown_element(const XMLElement* child, const XMLElement* parent, Names allowed) {
    if (!keeps(child->GetLineNum())) {
        fail(child, {}); // counted, not kept: the message is not worth building
        return;
    }
    const std::span<const std::string_view> names(allowed.begin(), allowed.size());
    std::string message =
        "unknown element " + tag(child->Name()) + " inside " + tag(parent->Name());
    if (const auto close = closest_name(child->Name(), names)) {
        message += "; did you mean " + tag(*close) + "?";
    } else {
        message += " (expected " + list_names(names, "<", ">") + ")";
    }
    fail(child, std::move(message));
}

bool Parser::take_once(const XMLElement*& slot, const XMLElement* child, const XMLElement* parent) {
    if (slot != nullptr) {
        fail(child,
             fmt::format("second {} inside {} (the first is at line {}; only one is allowed)",
                         tag(child->Name()), tag(parent->Name()), slot->GetLineNum()));
        return false;
    }
    slot = child;
    return true;
}

std::optional<float> Parser::number(const XMLElement* e, std::string_view name,
                                    std::optional<float> fallback) {
    const XMLAttribute* a = find(e, name);
    if (a == nullptr) {
        if (!fallback) {
            fail(e, tag(e->Name()) + " is missing attribute " + quote(name));
        }
        return fallback;
    }
    float value = 0.0F;
    const std::string_view text = a->Value();
    const NumberStatus status = parse_float(text, value);
    if (status == NumberStatus::Ok) {
        return value;
    }
    const std::string what = "attribute " + quote(a->Name()) + " of " + tag(e->Name());
    switch (status) {
    case NumberStatus::Ok:
        break;
    case NumberStatus::Empty:
        fail(a->GetLineNum(), what + " is empty; expected a number");
        break;
    case NumberStatus::Invalid:
        fail(a->GetLineNum(), what + " must be a number, got " + quote(text));
        break;
    case NumberStatus::NonFinite:
        fail(a->GetLineNum(), what + " must be a finite number, got " + quote(text));
        break;
    case NumberStatus::OutOfRange:
        fail(a->GetLineNum(), what + " is out of the float range, got " + quote(text));
        break;
    }
    return std::nullopt;
}

std::optional<float> Parser::number_in(const XMLElement* e, std::string_view name, float lo,
                                       float hi, std::optional<float> fallback) {
    const auto v = number(e, name, fallback);
    if (v && (*v < lo || *v > hi)) {
        const XMLAttribute* a = find(e, name);
        std::ostringstream range;
        range << "[" << lo << ", " << hi << "]";
        fail(a ? a->GetLineNum() : e->GetLineNum(),
             "attribute " + quote(a ? a->Name() : name) + " of " + tag(e->Name()) + " must be in " +
                 range.str() + ", got " + quote(a ? a->Value() : ""));
        return std::nullopt;
    }
    return v;
}

std::optional<glm::vec3> Parser::vec3(const XMLElement* e, std::string_view x, std::string_view y,
                                      std::string_view z) {
    const auto a = number(e, x);
    const auto b = number(e, y);
    const auto c = number(e, z);
    if (!a || !b || !c) {
        return std::nullopt;
    }
    return glm::vec3(*a, *b, *c);
}

std::optional<glm::vec3> Parser::colour(const XMLElement* e) {
    check_attributes(e, {"R", "G", "B"});
    no_children(e);
    const auto r = number_in(e, "R", 0.0F, 255.0F);
    const auto g = number_in(e, "G", 0.0F, 255.0F);
    const auto b = number_in(e, "B", 0.0F, 255.0F);
    if (!r || !g || !b) {
        return std::nullopt;
    }
    return glm::vec3(*r, *g, *b) / 255.0F;
}

std::optional<double> Parser::period(const XMLElement* e) {
    const auto t = number(e, "time");
    if (t && !(*t > 0.0F)) {
        const XMLAttribute* a = find(e, "time");
        fail(a->GetLineNum(), "attribute 'time' of " + tag(e->Name()) +
                                  " must be > 0 seconds, got " + quote(a->Value()));
        return std::nullopt;
    }
    if (!t) {
        return std::nullopt;
    }
    return static_cast<double>(*t);
}

} // namespace orrery::scene::detail
