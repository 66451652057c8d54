// The parser's entry points, <world>, <window> and <camera>.
#include "parser.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <tinyxml2.h>

#include "text.hpp"
#include "xml_bounds.hpp"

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
    // The detail names an element of the input ("XMLElement name=..."): shown like any input.
    detail = colon == std::string::npos ? std::string()
                                        : geometry::printable(detail.substr(colon + 2), 64);
    std::string what;
    switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        return "not an XML scene: the file holds no XML element";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
        return fmt::format("elements are nested deeper than {} levels, the XML parser's limit "
                           "(<world>, each <group> and the elements inside count); flatten the "
                           "hierarchy",
                           TINYXML2_MAX_ELEMENT_DEPTH);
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

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

// A view matrix is finite with orthonormal rows (glm::lookAt's s, u, -f). Tiny vectors underflow
// in float: their normalisation then gives infinities, or denormal garbage that is not unit.
bool view_is_finite(const glm::mat4& view) {
    if (!finite(view)) {
        return false;
    }
    for (int r = 0; r < 3; ++r) {
        const glm::vec3 row(view[0][r], view[1][r], view[2][r]);
        if (std::abs(glm::length(row) - 1.0F) > 1e-3F) {
            return false;
        }
    }
    return true;
}

// The projection evaluate() computes is finite for every aspect a window or an output size can
// have, 1/16384 .. 16384 (the extremes bound every entry).
bool projection_is_finite(float fov_degrees, float z_near, float z_far) {
    for (const float aspect : {1.0F / 16384.0F, 16384.0F}) {
        if (!finite(glm::perspective(glm::radians(fov_degrees), aspect, z_near, z_far))) {
            return false;
        }
    }
    return true;
}

} // namespace

LoadReport Parser::run(std::string_view text) {
    if (text.size() > max_scene_file_bytes) {
        fail(0, fmt::format("the scene is {}, more than the {} limit for a scene file",
                            geometry::byte_size_text(text.size()),
                            geometry::byte_size_text(max_scene_file_bytes)));
        return finish();
    }
    std::string_view body = trim(text);
    if (body.substr(0, 3) == "\xEF\xBB\xBF") { // UTF-8 byte order mark
        body = trim(body.substr(3));
    }
    if (body.empty()) {
        fail(0, "not an XML scene: the file is empty");
        return finish();
    }
    if (body.front() != '<') {
        const auto skipped = text.substr(0, static_cast<std::size_t>(body.data() - text.data()));
        fail(1 + static_cast<int>(std::count(skipped.begin(), skipped.end(), '\n')),
             "not an XML scene: the file does not start with an XML element");
        return finish();
    }
    // Bounds before tinyxml2 sees the text: its cost is quadratic in the attributes of an element.
    if (const auto problem = check_xml_bounds(text)) {
        fail(problem->line, problem->message);
        return finish();
    }
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
        fail(doc.ErrorLineNum(), describe_xml_error(doc));
        return finish();
    }
    const XMLElement* root = doc.RootElement();
    if (root == nullptr) {
        fail(1, "not an XML scene: the file holds no XML element");
        return finish();
    }
    if (!iequals(root->Name(), "world")) {
        fail(root, "the root element is " + tag(root->Name()) + ", expected <world>");
        return finish();
    }
    if (const XMLElement* extra = root->NextSiblingElement()) {
        fail(extra, "a second root element " + tag(extra->Name()) + " after <world>");
    }
    parse_world(root);
    return finish();
}

void Parser::parse_world(const XMLElement* world) {
    check_attributes(world, {});
    const XMLElement* window = nullptr;
    const XMLElement* camera = nullptr;
    const XMLElement* lights = nullptr;
    const XMLElement* group = nullptr;
    const XMLElement* skybox = nullptr;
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
        } else if (iequals(name, "skybox")) {
            if (take_once(skybox, c, world)) {
                parse_skybox(c);
            }
        } else if (iequals(name, "group")) {
            if (group != nullptr) {
                fail(c, fmt::format("second top-level <group> (the first is at line {}); a world "
                                    "has one top-level group: put both inside it",
                                    group->GetLineNum()));
            } else {
                group = c;
                parse_groups(c);
                check_world_extent();
            }
        } else {
            unknown_element(c, world, {"window", "camera", "lights", "group", "skybox"});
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
            fail(a->GetLineNum(),
                 fmt::format("attribute {} of <window> must be a whole number of pixels in [1, "
                             "{}], got {}",
                             quote(a->Name()), max_size, quote(a->Value())));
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
            const auto written = [&](std::string_view attribute, std::string_view fallback) {
                const XMLAttribute* a = find(c, attribute);
                return geometry::printable(a != nullptr ? trim(a->Value()) : fallback);
            };
            if (fov && !(*fov > 0.0F && *fov < 180.0F)) {
                fail(c, "<projection> fov must be in (0, 180) degrees, got " + written("fov", ""));
                valid = false;
            }
            if (z_near && !(*z_near > 0.0F)) {
                fail(c, "<projection> near must be > 0, got " + written("near", ""));
                valid = false;
            } else if (z_near && z_far && !(*z_far > *z_near)) {
                fail(c, "<projection> far must be greater than near, got near " +
                            written("near", "1") + " and far " + written("far", "1000"));
                valid = false;
            }
            if (valid && fov && z_near && z_far && !projection_is_finite(*fov, *z_near, *z_far)) {
                fail(c, fmt::format("<projection> fov {}, near {} and far {} overflow the "
                                    "single-precision projection matrix",
                                    *fov, *z_near, *z_far));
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
            if (glm::any(glm::greaterThan(glm::abs(*v), glm::vec3(max_camera_coordinate)))) {
                fail(c, fmt::format("the camera's {} ({}, {}, {}) is beyond ±1e18: camera "
                                    "coordinates that large overflow the single-precision view "
                                    "matrix",
                                    tag(c->Name()), v->x, v->y, v->z));
                valid = false;
                continue;
            }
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
    // Decided in double from the floats evaluate() uses, so that an overflow is never taken for
    // parallel vectors; then the float view matrix itself must come out finite and orthonormal.
    const glm::dvec3 view = glm::dvec3(cam.look_at) - glm::dvec3(cam.position);
    const glm::dvec3 up_vector(cam.up);
    if (view == glm::dvec3(0.0)) {
        fail(look_at, "the camera's <lookAt> equals its <position>: there is no view direction");
        return;
    }
    if (up_vector == glm::dvec3(0.0)) {
        fail(up, "the camera's <up> vector has zero length");
        return;
    }
    if (glm::length(glm::cross(glm::normalize(view), glm::normalize(up_vector))) < 1e-6) {
        if (up != nullptr) {
            fail(up, "the camera's <up> vector is parallel to the view direction "
                     "(lookAt - position); choose an up vector across the view");
        } else {
            fail(e, "the camera's default up vector (0, 1, 0) is parallel to the view direction "
                    "(lookAt - position); add an <up> across the view");
        }
        return;
    }
    if (!view_is_finite(glm::lookAt(cam.position, cam.look_at, cam.up))) {
        fail(e, fmt::format("the camera's view matrix underflows single precision: lookAt - "
                            "position (length {:.3g}) and up (length {:.3g}) must be longer than "
                            "about 1e-18",
                            glm::length(view), glm::length(up_vector)));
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
    // The same reader as the model files: race-free refusal of FIFOs and devices, bounded size.
    std::string text;
    if (const Status read = geometry::read_text_file(xml, text, max_scene_file_bytes); !read) {
        return report_error(xml, "cannot read the scene: " + read.error().message);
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
