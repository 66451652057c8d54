// <lights> and <light>: the course's three types and the phase-4 report's extensions.
#include "parser.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <tinyxml2.h>

#include "text.hpp"

namespace orrery::scene::detail {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

void Parser::parse_lights(const XMLElement* e) {
    check_attributes(e, {});
    scene_.lit = true;
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        if (iequals(c->Name(), "light")) {
            parse_light(c);
        } else {
            unknown_element(c, e, {"light"});
        }
    }
}

void Parser::parse_light(const XMLElement* e) {
    Light light;
    light.line = e->GetLineNum();
    const XMLAttribute* type = find(e, "type");
    if (type == nullptr) {
        fail(e, "<light> is missing attribute 'type' (point, directional or spot)");
        return;
    }
    const std::string_view type_name = trim(type->Value());
    if (iequals(type_name, "point")) {
        light.type = LightType::Point;
    } else if (iequals(type_name, "directional")) {
        light.type = LightType::Directional;
    } else if (iequals(type_name, "spot") || iequals(type_name, "spotlight")) {
        light.type = LightType::Spot;
    } else {
        constexpr std::string_view types[] = {"point", "directional", "spot", "spotlight"};
        std::string message = "unknown light type " + quote(type->Value());
        if (const auto close = closest_name(type_name, types)) {
            message += "; did you mean " + quote(*close) + "?";
        } else {
            message += " (expected point, directional or spot)";
        }
        fail(type->GetLineNum(), std::move(message));
        return;
    }
    bool valid = true;
    const bool positioned = light.type != LightType::Directional;
    const bool aimed = light.type != LightType::Point;
    // Attributes that belong to another light type get their own message.
    for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        const std::string n = to_lower(a->Name());
        const bool pos = n == "posx" || n == "posy" || n == "posz";
        const bool dir = n == "dirx" || n == "diry" || n == "dirz";
        const bool spot_only = n == "cutoff" || n == "outercutoff";
        const bool attenuation = n == "constant" || n == "linear" || n == "quadratic";
        if ((pos && !positioned) || (dir && !aimed) ||
            (spot_only && light.type != LightType::Spot) || (attenuation && !positioned)) {
            fail(a->GetLineNum(), "attribute " + quote(a->Name()) + " does not apply to a " +
                                      std::string(type_name) + " light");
            valid = false;
        }
    }
    switch (light.type) {
    case LightType::Point:
        valid &=
            check_attributes(e, {"type", "posx", "posy", "posz", "constant", "linear", "quadratic",
                                 "dirx", "diry", "dirz", "cutoff", "outerCutoff", "shadows"});
        break;
    case LightType::Directional:
        valid &=
            check_attributes(e, {"type", "dirx", "diry", "dirz", "posx", "posy", "posz", "cutoff",
                                 "outerCutoff", "constant", "linear", "quadratic", "shadows"});
        break;
    case LightType::Spot:
        valid &=
            check_attributes(e, {"type", "posx", "posy", "posz", "dirx", "diry", "dirz", "cutoff",
                                 "outerCutoff", "constant", "linear", "quadratic", "shadows"});
        break;
    }
    // Orrery's extension (docs/scene-format.md, "Shadows"): the light casts shadows.
    if (const XMLAttribute* shadows = find(e, "shadows")) {
        if (const auto b = parse_bool(shadows->Value())) {
            light.shadows = *b;
        } else {
            fail(shadows->GetLineNum(),
                 "attribute 'shadows' of <light> must be true or false, got " +
                     quote(shadows->Value()));
            valid = false;
        }
    }
    if (positioned) {
        if (const auto p = vec3(e, "posx", "posy", "posz")) {
            light.position = *p;
            // As the camera's coordinates: beyond, the view-space position and the squared
            // distances of the lighting overflow single precision.
            if (glm::any(glm::greaterThan(glm::abs(*p), glm::vec3(max_world_coordinate)))) {
                fail(e, fmt::format("the light's position ({}, {}, {}) is beyond ±{:g}: light "
                                    "coordinates that large overflow the single-precision "
                                    "lighting",
                                    p->x, p->y, p->z, max_world_coordinate));
                valid = false;
            }
        } else {
            valid = false;
        }
        const auto k0 = number(e, "constant", 1.0F);
        const auto k1 = number(e, "linear", 0.0F);
        const auto k2 = number(e, "quadratic", 0.0F);
        if (k0 && k1 && k2) {
            if (*k0 < 0.0F || *k1 < 0.0F || *k2 < 0.0F || *k0 + *k1 + *k2 <= 0.0F) {
                fail(e, "light attenuation constant, linear and quadratic must be >= 0 and not "
                        "all zero");
                valid = false;
            }
            light.constant = *k0;
            light.linear = *k1;
            light.quadratic = *k2;
        } else {
            valid = false;
        }
    }
    if (aimed) {
        if (const auto d = vec3(e, "dirx", "diry", "dirz")) {
            // Normalised in double, so a direction of 3e38 is (1, 0, 0), not an overflow to 0.
            const glm::dvec3 wide(*d);
            const double length = glm::length(wide);
            if (length == 0.0) {
                fail(e, "the light's direction (dirx, diry, dirz) has zero length");
                valid = false;
            } else {
                light.direction = glm::vec3(wide / length);
            }
        } else {
            valid = false;
        }
    }
    if (light.type == LightType::Spot) {
        auto cutoff = number(e, "cutoff");
        if (cutoff && !(*cutoff > 0.0F && *cutoff <= 90.0F)) {
            const XMLAttribute* a = find(e, "cutoff");
            fail(a->GetLineNum(), "attribute " + quote(a->Name()) +
                                      " of <light> must be in (0, 90] degrees, got " +
                                      quote(a->Value()));
            cutoff.reset();
            valid = false;
        }
        const auto outer = number_in(e, "outerCutoff", 0.0F, 90.0F, cutoff.value_or(0.0F));
        if (cutoff && outer && *outer < *cutoff) {
            fail(find(e, "outerCutoff")->GetLineNum(),
                 "attribute 'outerCutoff' of <light> must be >= cutoff (" +
                     geometry::printable(trim(find(e, "cutoff")->Value())) + "), got " +
                     quote(find(e, "outerCutoff")->Value()));
            valid = false;
        }
        if (cutoff && outer) {
            light.cutoff_degrees = *cutoff;
            light.outer_cutoff_degrees = *outer;
        } else {
            valid = false;
        }
    }
    const XMLElement* diffuse = nullptr;
    const XMLElement* ambient = nullptr;
    const XMLElement* specular = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        const std::string_view name = c->Name();
        const XMLElement** slot = iequals(name, "diffuse")    ? &diffuse
                                  : iequals(name, "ambient")  ? &ambient
                                  : iequals(name, "specular") ? &specular
                                                              : nullptr;
        if (slot == nullptr) {
            unknown_element(c, e, {"diffuse", "ambient", "specular"});
            continue;
        }
        if (!take_once(*slot, c, e)) {
            continue;
        }
        if (const auto rgb = colour(c)) {
            (slot == &diffuse   ? light.diffuse
             : slot == &ambient ? light.ambient
                                : light.specular) = *rgb;
        } else {
            valid = false;
        }
    }
    if (valid) {
        scene_.lights.push_back(light);
    }
}

} // namespace orrery::scene::detail
