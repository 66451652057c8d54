// The parser's entry points, its attribute helpers, and <world>, <window>, <camera>, <lights>.
#include "parser.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>
#include <utility>

#include <glm/geometric.hpp>
#include <tinyxml2.h>

#include "text.hpp"

namespace orrery::scene {

namespace detail {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

namespace {

std::string quote(std::string_view s) {
    return "'" + std::string(s) + "'";
}
std::string tag(std::string_view s) {
    return "<" + std::string(s) + ">";
}

// tinyxml2's ErrorStr() reads "Error=XML_ERROR_X ErrorID=N (0x..) Line number=L: detail"; keep
// the detail and say the rest in words.
std::string describe_xml_error(const tinyxml2::XMLDocument& doc) {
    std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
    const auto colon = detail.find(": ");
    detail = colon == std::string::npos ? std::string() : detail.substr(colon + 2);
    std::string what;
    switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        return "not an XML scene: the file holds no XML element";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
        return "elements are nested deeper than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
               " levels, the XML parser's limit (<world>, each <group> and the elements inside "
               "count); flatten the hierarchy";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        what = "a closing tag does not match";
        break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
        what = "malformed element";
        break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
        what = "malformed attribute";
        break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
        what = "malformed text";
        break;
    case tinyxml2::XML_ERROR_PARSING_CDATA:
        what = "malformed CDATA section";
        break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
        what = "malformed comment";
        break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
        what = "malformed declaration";
        break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
        what = "malformed markup";
        break;
    default:
        what = "malformed XML";
        break;
    }
    return "not well-formed XML: " + what + (detail.empty() ? "" : " (" + detail + ")");
}

} // namespace

Parser::Parser(std::string source_name, std::filesystem::path folder)
    : source_(std::move(source_name)), folder_(std::move(folder)) {}

void Parser::fail(int line, std::string message) {
    errors_.push_back(Error{source_, line, std::move(message)});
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
    bool clean = true;
    for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        const std::string_view name = a->Name();
        for (const XMLAttribute* b = e->FirstAttribute(); b != a; b = b->Next()) {
            if (iequals(b->Name(), name)) {
                fail(a->GetLineNum(), "attribute " + quote(name) + " of " + tag(e->Name()) +
                                          " repeats " + quote(b->Name()) +
                                          " (names are case-insensitive)");
                clean = false;
            }
        }
        if (std::none_of(allowed.begin(), allowed.end(),
                         [&](std::string_view n) { return iequals(n, name); })) {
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
            clean = false;
        }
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
        fail(child, "second " + tag(child->Name()) + " inside " + tag(parent->Name()) +
                        " (the first is at line " + std::to_string(slot->GetLineNum()) +
                        "; only one is allowed)");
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
    if (status == NumberStatus::ok) {
        return value;
    }
    const std::string what = "attribute " + quote(a->Name()) + " of " + tag(e->Name());
    switch (status) {
    case NumberStatus::ok:
        break;
    case NumberStatus::empty:
        fail(a->GetLineNum(), what + " is empty; expected a number");
        break;
    case NumberStatus::invalid:
        fail(a->GetLineNum(), what + " must be a number, got " + quote(text));
        break;
    case NumberStatus::non_finite:
        fail(a->GetLineNum(), what + " must be a finite number, got " + quote(text));
        break;
    case NumberStatus::out_of_range:
        fail(a->GetLineNum(), what + " is out of range, got " + quote(text));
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

LoadReport Parser::run(std::string_view text) {
    std::string_view body = trim(text);
    if (body.substr(0, 3) == "\xEF\xBB\xBF") { // UTF-8 byte order mark
        body = trim(body.substr(3));
    }
    if (body.empty()) {
        fail(0, "not an XML scene: the file is empty");
        return LoadReport{std::nullopt, std::move(errors_)};
    }
    if (body.front() != '<') {
        const auto skipped = text.substr(0, static_cast<std::size_t>(body.data() - text.data()));
        fail(1 + static_cast<int>(std::count(skipped.begin(), skipped.end(), '\n')),
             "not an XML scene: the file does not start with an XML element");
        return LoadReport{std::nullopt, std::move(errors_)};
    }
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
        fail(doc.ErrorLineNum(), describe_xml_error(doc));
        return LoadReport{std::nullopt, std::move(errors_)};
    }
    const XMLElement* root = doc.RootElement();
    if (root == nullptr) {
        fail(1, "not an XML scene: the file holds no XML element");
        return LoadReport{std::nullopt, std::move(errors_)};
    }
    if (!iequals(root->Name(), "world")) {
        fail(root, "the root element is " + tag(root->Name()) + ", expected <world>");
        return LoadReport{std::nullopt, std::move(errors_)};
    }
    if (const XMLElement* extra = root->NextSiblingElement()) {
        fail(extra, "a second root element " + tag(extra->Name()) + " after <world>");
    }
    parse_world(root);
    std::stable_sort(errors_.begin(), errors_.end(),
                     [](const Error& a, const Error& b) { return a.line < b.line; });
    if (!errors_.empty()) {
        return LoadReport{std::nullopt, std::move(errors_)};
    }
    return LoadReport{std::move(scene_), {}};
}

void Parser::parse_world(const XMLElement* world) {
    check_attributes(world, {});
    const XMLElement* window = nullptr;
    const XMLElement* camera = nullptr;
    const XMLElement* lights = nullptr;
    const XMLElement* group = nullptr;
    for (const XMLElement* c = world->FirstChildElement(); c != nullptr;
         c = c->NextSiblingElement()) {
        const std::string_view name = c->Name();
        if (iequals(name, "window")) {
            if (take_once(window, c, world)) {
                parse_window(c);
            }
        } else if (iequals(name, "camera")) {
            if (take_once(camera, c, world)) {
                parse_camera(c);
            }
        } else if (iequals(name, "lights")) {
            if (take_once(lights, c, world)) {
                parse_lights(c);
            }
        } else if (iequals(name, "group")) {
            if (group != nullptr) {
                fail(c, "second top-level <group> (the first is at line " +
                            std::to_string(group->GetLineNum()) +
                            "); a world has one top-level group: put both inside it");
            } else {
                group = c;
                parse_groups(c);
            }
        } else {
            unknown_element(c, world, {"window", "camera", "lights", "group"});
        }
    }
    if (camera == nullptr) {
        fail(world, "<world> has no <camera>");
    }
    if (group == nullptr) {
        fail(world, "<world> has no <group>");
    }
}

void Parser::parse_window(const XMLElement* e) {
    check_attributes(e, {"width", "height"});
    no_children(e);
    constexpr int max_size = 16384;
    auto read = [&](std::string_view name, int& out) {
        const XMLAttribute* a = find(e, name);
        if (a == nullptr) {
            fail(e, "<window> is missing attribute " + quote(name));
            return;
        }
        int value = 0;
        if (parse_int(a->Value(), value) != NumberStatus::ok || value < 1 || value > max_size) {
            fail(a->GetLineNum(), "attribute " + quote(a->Name()) +
                                      " of <window> must be a whole number of pixels in [1, " +
                                      std::to_string(max_size) + "], got " + quote(a->Value()));
            return;
        }
        out = value;
    };
    read("width", scene_.window.width);
    read("height", scene_.window.height);
}

void Parser::parse_camera(const XMLElement* e) {
    check_attributes(e, {});
    const XMLElement* position = nullptr;
    const XMLElement* look_at = nullptr;
    const XMLElement* up = nullptr;
    const XMLElement* projection = nullptr;
    bool valid = true;
    Camera& cam = scene_.camera;
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        const std::string_view name = c->Name();
        const XMLElement** slot = nullptr;
        if (iequals(name, "position")) {
            slot = &position;
        } else if (iequals(name, "lookAt")) {
            slot = &look_at;
        } else if (iequals(name, "up")) {
            slot = &up;
        } else if (iequals(name, "projection")) {
            slot = &projection;
        } else {
            unknown_element(c, e, {"position", "lookAt", "up", "projection"});
            continue;
        }
        if (!take_once(*slot, c, e)) {
            continue;
        }
        no_children(c);
        if (slot == &projection) {
            check_attributes(c, {"fov", "near", "far"});
            const auto fov = number(c, "fov", 60.0F);
            const auto z_near = number(c, "near", 1.0F);
            const auto z_far = number(c, "far", 1000.0F);
            if (fov && !(*fov > 0.0F && *fov < 180.0F)) {
                fail(c, "<projection> fov must be in (0, 180) degrees, got " +
                            std::string(find(c, "fov")->Value()));
                valid = false;
            }
            if (z_near && !(*z_near > 0.0F)) {
                fail(c,
                     "<projection> near must be > 0, got " + std::string(find(c, "near")->Value()));
                valid = false;
            } else if (z_near && z_far && !(*z_far > *z_near)) {
                fail(c, "<projection> far must be greater than near, got near " +
                            std::string(find(c, "near") ? find(c, "near")->Value() : "1") +
                            " and far " +
                            std::string(find(c, "far") ? find(c, "far")->Value() : "1000"));
                valid = false;
            }
            if (fov && z_near && z_far) {
                cam.fov_degrees = *fov;
                cam.z_near = *z_near;
                cam.z_far = *z_far;
            } else {
                valid = false;
            }
            continue;
        }
        check_attributes(c, {"x", "y", "z"});
        if (const auto v = vec3(c, "x", "y", "z")) {
            (slot == &position ? cam.position : slot == &look_at ? cam.look_at : cam.up) = *v;
        } else {
            valid = false;
        }
    }
    if (position == nullptr) {
        fail(e, "<camera> is missing <position>");
        valid = false;
    }
    if (look_at == nullptr) {
        fail(e, "<camera> is missing <lookAt>");
        valid = false;
    }
    if (!valid) {
        return;
    }
    const glm::vec3 view = cam.look_at - cam.position;
    if (glm::length(view) == 0.0F) {
        fail(look_at, "the camera's <lookAt> equals its <position>: there is no view direction");
        return;
    }
    if (glm::length(cam.up) == 0.0F) {
        fail(up, "the camera's <up> vector has zero length");
        return;
    }
    if (glm::length(glm::cross(glm::normalize(view), glm::normalize(cam.up))) < 1e-6F) {
        if (up != nullptr) {
            fail(up, "the camera's <up> vector is parallel to the view direction "
                     "(lookAt - position); choose an up vector across the view");
        } else {
            fail(e, "the camera's default up vector (0, 1, 0) is parallel to the view direction "
                    "(lookAt - position); add an <up> across the view");
        }
    }
}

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
        light.type = LightType::point;
    } else if (iequals(type_name, "directional")) {
        light.type = LightType::directional;
    } else if (iequals(type_name, "spot") || iequals(type_name, "spotlight")) {
        light.type = LightType::spot;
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
    const bool positioned = light.type != LightType::directional;
    const bool aimed = light.type != LightType::point;
    // Attributes that belong to another light type get their own message.
    for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        const std::string n = to_lower(a->Name());
        const bool pos = n == "posx" || n == "posy" || n == "posz";
        const bool dir = n == "dirx" || n == "diry" || n == "dirz";
        const bool spot_only = n == "cutoff" || n == "outercutoff";
        const bool attenuation = n == "constant" || n == "linear" || n == "quadratic";
        if ((pos && !positioned) || (dir && !aimed) ||
            (spot_only && light.type != LightType::spot) || (attenuation && !positioned)) {
            fail(a->GetLineNum(), "attribute " + quote(a->Name()) + " does not apply to a " +
                                      std::string(type_name) + " light");
            valid = false;
        }
    }
    switch (light.type) {
    case LightType::point:
        valid &=
            check_attributes(e, {"type", "posx", "posy", "posz", "constant", "linear", "quadratic",
                                 "dirx", "diry", "dirz", "cutoff", "outerCutoff"});
        break;
    case LightType::directional:
        valid &= check_attributes(e, {"type", "dirx", "diry", "dirz", "posx", "posy", "posz",
                                      "cutoff", "outerCutoff", "constant", "linear", "quadratic"});
        break;
    case LightType::spot:
        valid &= check_attributes(e, {"type", "posx", "posy", "posz", "dirx", "diry", "dirz",
                                      "cutoff", "outerCutoff", "constant", "linear", "quadratic"});
        break;
    }
    if (positioned) {
        if (const auto p = vec3(e, "posx", "posy", "posz")) {
            light.position = *p;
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
            if (glm::length(*d) == 0.0F) {
                fail(e, "the light's direction (dirx, diry, dirz) has zero length");
                valid = false;
            } else {
                light.direction = glm::normalize(*d);
            }
        } else {
            valid = false;
        }
    }
    if (light.type == LightType::spot) {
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
                     std::string(find(e, "cutoff")->Value()) + "), got " +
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

} // namespace detail

namespace {

LoadReport report_error(const std::filesystem::path& xml, std::string message) {
    return LoadReport{std::nullopt, {Error{xml.string(), 0, std::move(message)}}};
}

std::filesystem::path folder_of(const std::filesystem::path& source) {
    std::error_code ec;
    std::filesystem::path folder = std::filesystem::absolute(source, ec).parent_path();
    return ec ? source.parent_path() : folder;
}

} // namespace

LoadReport parse_scene(std::string_view xml_text, const std::filesystem::path& source) {
    detail::Parser parser(source.string(), folder_of(source));
    LoadReport report = parser.run(xml_text);
    if (report.scene) {
        report.scene->source = source;
    }
    return report;
}

LoadReport load_scene_report(const std::filesystem::path& xml) {
    std::error_code ec;
    const auto status = std::filesystem::status(xml, ec);
    if (!std::filesystem::exists(status)) {
        return report_error(xml, "cannot read the scene: no such file");
    }
    if (!std::filesystem::is_regular_file(status)) {
        return report_error(xml, "cannot read the scene: not a regular file");
    }
    std::ifstream in(xml, std::ios::binary);
    if (!in) {
        return report_error(xml, "cannot read the scene: the file cannot be opened");
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        return report_error(xml, "cannot read the scene: a read error occurred");
    }
    return parse_scene(text, xml);
}

Result<Scene> load_scene(const std::filesystem::path& xml) {
    LoadReport report = load_scene_report(xml);
    if (!report.ok()) {
        return report.errors.front();
    }
    return std::move(*report.scene);
}

} // namespace orrery::scene
