// <group> hierarchies, <transform>, <models>, <color> and the model / texture tables.
#include "parser.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <system_error>
#include <variant>
#include <vector>

#include <glm/geometric.hpp>
#include <tinyxml2.h>

#include "text.hpp"

namespace orrery::scene::detail {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

void Parser::check_world_extent() {
    // A bound, in double, on how far each group's world matrix can move a point of its models and
    // how much it can scale them, over every time: each translation adds its length times the
    // scale so far, each scale multiplies by its largest factor, rotations keep lengths, and a
    // Catmull-Rom loop stays within 1.25 times its farthest point (the absolute basis weights sum
    // to at most 1.25). Beyond max_world_coordinate the float matrices (and the view matrix times
    // them) overflow to inf and NaN: refused here, at the group, instead of drawing nothing.
    struct Extent {
        double scale = 1.0;
        double reach = 0.0;
    };
    std::vector<Extent> extent(scene_.nodes.size());
    const double limit = max_world_coordinate;
    for (std::size_t i = 0; i < scene_.nodes.size(); ++i) {
        const Node& node = scene_.nodes[i];
        Extent e = node.parent == no_parent ? Extent{} : extent[node.parent];
        const auto length = [](glm::vec3 v) { return glm::length(glm::dvec3(v)); };
        for (const TransformOp& op : scene_.ops_of(node)) {
            if (const auto* t = std::get_if<Translate>(&op)) {
                e.reach += e.scale * length(t->offset);
            } else if (const auto* s = std::get_if<Scale>(&op)) {
                const glm::dvec3 f = glm::abs(glm::dvec3(s->factors));
                e.scale *= std::max({f.x, f.y, f.z});
            } else if (const auto* c = std::get_if<CurveTranslate>(&op)) {
                double farthest = 0.0;
                for (const glm::vec3 p : c->points) {
                    farthest = std::max(farthest, length(p));
                }
                e.reach += e.scale * 1.25 * farthest;
            }
        }
        extent[i] = e;
        if (e.scale > limit || e.reach > limit) {
            fail(node.line,
                 fmt::format("this <group>'s transforms, with those of the groups around it, "
                             "scale its models by up to {:.3g} and move them up to {:.3g} from the "
                             "origin, beyond ±{:g}: world coordinates that large overflow the "
                             "single-precision matrices",
                             e.scale, e.reach, limit));
            return; // its inner groups would only repeat it
        }
    }
}

void Parser::parse_groups(const XMLElement* top) {
    // An explicit stack instead of recursion: depth is bounded only by what tinyxml2 accepted.
    // Children are pushed in reverse so they pop in document order, which yields pre-order.
    struct Pending {
        const XMLElement* element;
        std::uint32_t parent;
        std::uint32_t depth;
    };
    std::vector<Pending> stack{{top, no_parent, 0}};
    std::vector<const XMLElement*> children;
    while (!stack.empty()) {
        const Pending at = stack.back();
        stack.pop_back();
        const XMLElement* e = at.element;
        check_attributes(e, {});
        Node node;
        node.parent = at.parent;
        node.depth = at.depth;
        node.line = e->GetLineNum();
        const XMLElement* transform = nullptr;
        const XMLElement* models = nullptr;
        children.clear();
        for (const XMLElement* c = e->FirstChildElement(); c != nullptr;
             c = c->NextSiblingElement()) {
            const std::string_view name = c->Name();
            if (iequals(name, "transform")) {
                take_once(transform, c, e);
            } else if (iequals(name, "models")) {
                take_once(models, c, e);
            } else if (iequals(name, "group")) {
                children.push_back(c);
            } else {
                unknown_element(c, e, {"transform", "models", "group"});
            }
        }
        node.first_op = static_cast<std::uint32_t>(scene_.ops.size());
        if (transform != nullptr) {
            parse_transform(transform);
        }
        node.op_count = static_cast<std::uint32_t>(scene_.ops.size()) - node.first_op;
        node.first_instance = static_cast<std::uint32_t>(scene_.instances.size());
        if (models != nullptr) {
            parse_models(models);
        }
        node.instance_count =
            static_cast<std::uint32_t>(scene_.instances.size()) - node.first_instance;
        const auto index = static_cast<std::uint32_t>(scene_.nodes.size());
        scene_.nodes.push_back(node);
        for (auto it = children.rbegin(); it != children.rend(); ++it) {
            stack.push_back({*it, index, at.depth + 1});
        }
    }
}

void Parser::parse_transform(const XMLElement* e) {
    check_attributes(e, {});
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        const std::string_view name = c->Name();
        if (iequals(name, "translate")) {
            parse_translate(c);
        } else if (iequals(name, "rotate")) {
            parse_rotate(c);
        } else if (iequals(name, "scale")) {
            check_attributes(c, {"x", "y", "z"});
            no_children(c);
            if (const auto v = vec3(c, "x", "y", "z")) {
                scene_.ops.emplace_back(Scale{*v});
            }
        } else {
            unknown_element(c, e, {"translate", "rotate", "scale"});
        }
    }
}

void Parser::parse_translate(const XMLElement* e) {
    if (!has(e, "time")) {
        check_attributes(e, {"x", "y", "z"});
        for (const XMLElement* c = e->FirstChildElement(); c != nullptr;
             c = c->NextSiblingElement()) {
            fail(c, "unexpected " + tag(c->Name()) +
                        " inside a <translate> without 'time' (a curve needs time=\"seconds\")");
        }
        if (const auto v = vec3(e, "x", "y", "z")) {
            scene_.ops.emplace_back(Translate{*v});
        }
        return;
    }
    bool valid = true;
    for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        if (iequals(a->Name(), "x") || iequals(a->Name(), "y") || iequals(a->Name(), "z")) {
            fail(a->GetLineNum(), "attribute " + quote(a->Name()) +
                                      " cannot be combined with 'time' on <translate>: a timed "
                                      "translate follows its <point>s");
            valid = false;
        }
    }
    valid &= check_attributes(e, {"time", "align", "x", "y", "z"});
    CurveTranslate curve;
    const auto seconds = period(e);
    valid &= seconds.has_value();
    curve.period_seconds = seconds.value_or(1.0);
    if (const XMLAttribute* align = find(e, "align")) {
        if (const auto b = parse_bool(align->Value())) {
            curve.align = *b;
        } else {
            fail(align->GetLineNum(),
                 "attribute 'align' of <translate> must be true or false, got " +
                     quote(align->Value()));
            valid = false;
        }
    }
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        if (!iequals(c->Name(), "point")) {
            unknown_element(c, e, {"point"});
            valid = false;
            continue;
        }
        check_attributes(c, {"x", "y", "z"});
        no_children(c);
        if (const auto p = vec3(c, "x", "y", "z")) {
            curve.points.push_back(*p);
        } else {
            valid = false;
        }
    }
    if (valid && curve.points.size() < 4) {
        fail(e, fmt::format(
                    "a timed <translate> needs at least 4 <point>s for a Catmull-Rom loop, got {}",
                    curve.points.size()));
        valid = false;
    }
    if (valid) {
        scene_.ops.emplace_back(std::move(curve));
    }
}

void Parser::parse_rotate(const XMLElement* e) {
    check_attributes(e, {"angle", "time", "x", "y", "z"});
    no_children(e);
    const bool has_angle = has(e, "angle");
    const bool has_time = has(e, "time");
    if (has_angle && has_time) {
        fail(e, "<rotate> has both 'angle' and 'time'; give one (degrees, or seconds per turn)");
        return;
    }
    if (!has_angle && !has_time) {
        fail(e, "<rotate> needs 'angle' (degrees) or 'time' (seconds per full turn)");
        return;
    }
    const auto axis = vec3(e, "x", "y", "z");
    std::optional<float> angle;
    std::optional<double> seconds;
    if (has_angle) {
        angle = number(e, "angle");
    } else {
        seconds = period(e);
    }
    if (!axis || (!angle && !seconds)) {
        return;
    }
    // Normalised in double: any finite axis has a finite length there (3e38 squared overflows a
    // float and would give a zero or NaN axis).
    const glm::dvec3 wide(*axis);
    const double length = glm::length(wide);
    if (length == 0.0) {
        fail(e, "the rotation axis (x, y, z) of <rotate> has zero length");
        return;
    }
    const glm::vec3 unit(wide / length);
    if (angle) {
        scene_.ops.emplace_back(Rotate{*angle, unit});
    } else {
        scene_.ops.emplace_back(TimedRotate{*seconds, unit});
    }
}

void Parser::parse_models(const XMLElement* e) {
    check_attributes(e, {});
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        if (iequals(c->Name(), "model")) {
            parse_model(c);
        } else {
            unknown_element(c, e, {"model"});
        }
    }
}

void Parser::parse_model(const XMLElement* e) {
    check_attributes(e, {"file"});
    ModelInstance instance;
    instance.line = e->GetLineNum();
    const auto model = add_file(e, false);
    bool valid = model.has_value();
    const XMLElement* texture = nullptr;
    const XMLElement* color = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        const std::string_view name = c->Name();
        if (iequals(name, "texture")) {
            if (take_once(texture, c, e)) {
                check_attributes(c, {"file"});
                no_children(c);
                instance.texture = add_file(c, true);
                valid &= instance.texture.has_value();
            }
        } else if (iequals(name, "color")) {
            if (take_once(color, c, e)) {
                instance.material = parse_color(c);
                instance.color_given = true;
            }
        } else {
            unknown_element(c, e, {"texture", "color"});
        }
    }
    if (valid) {
        instance.model = *model;
        scene_.instances.push_back(instance);
    }
}

Material Parser::parse_color(const XMLElement* e) {
    check_attributes(e, {});
    Material m;
    const XMLElement* seen[5] = {nullptr, nullptr, nullptr, nullptr, nullptr};
    constexpr std::string_view names[] = {"diffuse", "ambient", "specular", "emissive",
                                          "shininess"};
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        const auto at = std::find_if(std::begin(names), std::end(names),
                                     [&](std::string_view n) { return iequals(n, c->Name()); });
        if (at == std::end(names)) {
            unknown_element(c, e, {"diffuse", "ambient", "specular", "emissive", "shininess"});
            continue;
        }
        const auto k = static_cast<std::size_t>(at - std::begin(names));
        if (!take_once(seen[k], c, e)) {
            continue;
        }
        if (k == 4) {
            check_attributes(c, {"value"});
            no_children(c);
            if (const auto v = number_in(c, "value", 0.0F, 128.0F)) {
                m.shininess = *v;
            }
            continue;
        }
        if (const auto rgb = colour(c)) {
            glm::vec3* slots[] = {&m.diffuse, &m.ambient, &m.specular, &m.emissive};
            *slots[k] = *rgb;
        }
    }
    return m;
}

std::optional<std::uint32_t> Parser::add_file(const XMLElement* e, bool texture) {
    const XMLAttribute* file = find(e, "file");
    if (file == nullptr) {
        fail(e, tag(e->Name()) + " is missing attribute 'file'");
        return std::nullopt;
    }
    // Scenes name the same file many times: look the spelling up before resolving the path.
    // Each distinct spelling is checked (and, when bad, reported) once.
    auto& spelled = texture ? texture_spelling_ : model_spelling_;
    if (const auto known = spelled.find(file->Value()); known != spelled.end()) {
        return known->second == no_parent ? std::nullopt : std::optional(known->second);
    }
    const auto id = add_resolved_file(file, texture);
    spelled.emplace(file->Value(), id.value_or(no_parent));
    return id;
}

std::optional<std::uint32_t> Parser::add_resolved_file(const XMLAttribute* file, bool texture) {
    const char* kind = texture ? "texture" : "model";
    const int line = file->GetLineNum();
    auto resolved = resolve_scene_path(file->Value(), folder_);
    if (!resolved) {
        fail(line, std::string(kind) + " file: " + resolved.error().message);
        return std::nullopt;
    }
    auto& index = texture ? texture_index_ : model_index_;
    auto& table = texture ? scene_.textures : scene_.models;
    const std::string key = resolved->string();
    if (const auto found = index.find(key); found != index.end()) {
        if (found->second == no_parent) {
            return std::nullopt; // already reported at its first use
        }
        return found->second; // another spelling of a known file
    }
    std::string written(trim(file->Value()));
    std::replace(written.begin(), written.end(), '\\', '/');
    std::error_code ec;
    const auto status = std::filesystem::status(*resolved, ec);
    if (!std::filesystem::exists(status)) {
        fail(line, std::string(kind) + " file " + quote_path(written) + " not found (looked for " +
                       show_path(resolved->string()) + ")");
        index.emplace(key, no_parent);
        return std::nullopt;
    }
    if (!std::filesystem::is_regular_file(status)) {
        fail(line, std::string(kind) + " file " + quote_path(written) + " is not a regular file (" +
                       show_path(resolved->string()) + ")");
        index.emplace(key, no_parent);
        return std::nullopt;
    }
    const auto id = static_cast<std::uint32_t>(table.size());
    table.push_back(FileEntry{*resolved, written, line});
    index.emplace(key, id);
    return id;
}

} // namespace orrery::scene::detail
