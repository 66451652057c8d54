// The parser's entry points, <world>, <window> and <camera>.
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
        if (parse_int(a->Value(), value) != NumberStatus::Ok || value < 1 || value > max_size) {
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
