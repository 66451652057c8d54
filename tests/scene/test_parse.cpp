// The dialect's accepted forms: defaults, spellings, extensions, paths, deep nesting.
#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>

#include <cmath>
#include <string>
#include <variant>

#include <doctest/doctest.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "helpers.hpp"

using namespace orrery::scene;
namespace fs = std::filesystem;

namespace {

Scene parse_ok(const std::string& xml, const fs::path& dir) {
    LoadReport report = parse_scene(xml, dir / "scene.xml");
    for (const auto& e : report.errors) {
        FAIL_CHECK(e.describe());
    }
    REQUIRE(report.ok());
    return std::move(*report.scene);
}

fs::path folder_with_box(const char* name) {
    const fs::path dir = test::scratch_dir(name);
    test::touch(dir / "box.3d");
    return dir;
}

bool near(glm::vec3 a, glm::vec3 b, float tol = 1e-5F) {
    return glm::length(a - b) <= tol;
}

} // namespace

TEST_CASE("parse: defaults for window, up, projection, material, and no lights") {
    const fs::path dir = folder_with_box("defaults");
    const Scene s = parse_ok("<world><camera><position x=\"3\" y=\"2\" z=\"1\"/>"
                             "<lookAt x=\"0\" y=\"0\" z=\"0\"/></camera>"
                             "<group><models><model file=\"box.3d\"/></models></group></world>",
                             dir);
    CHECK(s.window == Window{512, 512});
    CHECK(s.camera.up == glm::vec3(0, 1, 0));
    CHECK(s.camera.fov_degrees == 60.0F);
    CHECK(s.camera.z_near == 1.0F);
    CHECK(s.camera.z_far == 1000.0F);
    CHECK_FALSE(s.lit);
    CHECK(s.lights.empty());
    REQUIRE(s.instances.size() == 1);
    CHECK(s.instances[0].material == Material{});
    CHECK_FALSE(s.instances[0].texture.has_value());
    CHECK(s.models[0].path == dir / "box.3d");
    CHECK(s.models[0].file == "box.3d");
    // Only the projection attributes that are written replace the defaults.
    const Scene p = parse_ok(test::scene_text("").insert(test::scene_text("").find("</camera>"),
                                                         "<projection fov=\"30\"/>\n"),
                             dir);
    CHECK(p.camera.fov_degrees == 30.0F);
    CHECK(p.camera.z_far == 1000.0F);
}

TEST_CASE("parse: the course's spellings - case, spot/spotlight, True, CRLF, spaces, comments") {
    const fs::path dir = folder_with_box("spellings");
    const std::string xml =
        "<?xml version=\"1.0\"?>\r\n<!-- a comment -->\r\n<world>\r\n"
        "<camera><position x = \"5\" y =\"5\" z= \"5\" /><LookAt X=\"0\" Y=\"0\" "
        "Z=\"0\"/></camera>\r\n"
        "<lights>\r\n"
        "  <light type=\"SpotLight\" posX=\"0\" posY=\"2\" posZ=\"4\" dirX=\"0\" dirY=\"-2\" "
        "dirZ=\"-4\" cutOff=\"10\"/>\r\n"
        "  <light type=\"spot\" posx=\"0\" posy=\"2\" posz=\"4\" dirx=\"0\" diry=\"-2\" "
        "dirz=\"-4\" "
        "cutoff=\"10\" outerCutOff=\"15\" constant=\"0.5\" linear=\"0.1\" quadratic=\"0.01\">\r\n"
        "    <diffuse R=\"255\" G=\"128\" B=\"0\"/><ambient r=\"10\" g=\"20\" b=\"30\"/>"
        "<specular R=\"0\" G=\"0\" B=\"0\"/>\r\n"
        "  </light>\r\n"
        "  <light type=\"Directional\" dirx=\"0\" diry=\"3\" dirz=\"0\"/>\r\n"
        "</lights>\r\n"
        "<group><transform><scale x=\"1\" y=\"1\" z=\"1\"/>>stray text<!--rotate angle=-90 x=\"1\" "
        "y=\"0\" z=\"0\" /--></transform>\r\n"
        "<models><model file = \"box.3d\"><color><diffuse R=\"200\" G=\"200\" B=\"000\"/>"
        "<shininess value=\"64\"/></color></model></models>\r\n"
        "<group><transform><translate time=\"4\" align=\"True\"><point x=\"0\" y=\"0\" z=\"4\"/>"
        "<point x=\"4\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"0\" z=\"-4\"/>"
        "<point x=\"-4\" y=\"0\" z=\"0\"/></translate></transform></group>\r\n"
        "</group>\r\n</world>\r\n";
    const Scene s = parse_ok(xml, dir);
    CHECK(s.lit);
    REQUIRE(s.lights.size() == 3);
    // Report extensions default: white diffuse and specular, black ambient, no attenuation,
    // a hard-edged cone.
    CHECK(s.lights[0].type == LightType::Spot);
    CHECK(s.lights[0].line == 6);
    CHECK(s.lights[0].diffuse == glm::vec3(1));
    CHECK(s.lights[0].specular == glm::vec3(1));
    CHECK(s.lights[0].ambient == glm::vec3(0));
    CHECK(s.lights[0].constant == 1.0F);
    CHECK(s.lights[0].linear == 0.0F);
    CHECK(s.lights[0].quadratic == 0.0F);
    CHECK(s.lights[0].outer_cutoff_degrees == 10.0F);
    CHECK(near(s.lights[0].direction, glm::normalize(glm::vec3(0, -2, -4))));
    // And written out.
    CHECK(s.lights[1].outer_cutoff_degrees == 15.0F);
    CHECK(s.lights[1].constant == 0.5F);
    CHECK(s.lights[1].linear == 0.1F);
    CHECK(s.lights[1].quadratic == 0.01F);
    CHECK(s.lights[1].diffuse == glm::vec3(1.0F, 128.0F / 255.0F, 0.0F));
    CHECK(s.lights[1].ambient == glm::vec3(10.0F, 20.0F, 30.0F) / 255.0F);
    CHECK(s.lights[1].specular == glm::vec3(0));
    CHECK(s.lights[2].type == LightType::Directional);
    CHECK(s.lights[2].direction == glm::vec3(0, 1, 0)); // towards the light, normalised
    // Missing <color> children keep their defaults.
    const Material& m = s.instances[0].material;
    CHECK(m.diffuse == glm::vec3(200.0F / 255.0F, 200.0F / 255.0F, 0.0F));
    CHECK(m.ambient == Material{}.ambient);
    CHECK(m.shininess == 64.0F);
    REQUIRE(s.nodes.size() == 2);
    REQUIRE(s.nodes[1].op_count == 1);
    CHECK(std::get<CurveTranslate>(s.ops[s.nodes[1].first_op]).align);
}

TEST_CASE(
    "parse: paths - subfolders, backslashes, '..' inside the folder, one table entry per file") {
    const fs::path dir = test::scratch_dir("paths");
    test::touch(dir / "models" / "box.3d");
    test::touch(dir / "tex" / "a.jpg");
    const Scene s = parse_ok(test::scene_text("<models>\n"
                                              "<model file=\"models/box.3d\"/>\n"
                                              "<model file=\"models\\box.3d\"><texture "
                                              "file=\"tex\\a.jpg\"/></model>\n"
                                              "<model file=\"tex/../models/./box.3d\"><texture "
                                              "file=\"tex/a.jpg\"/></model>\n"
                                              "</models>\n"),
                             dir);
    REQUIRE(s.models.size() == 1);
    REQUIRE(s.textures.size() == 1);
    CHECK(s.models[0].path == dir / "models" / "box.3d");
    CHECK(s.models[0].file == "models/box.3d");
    CHECK(s.models[0].line == 9);
    CHECK(s.textures[0].path == dir / "tex" / "a.jpg");
    REQUIRE(s.instances.size() == 3);
    for (const ModelInstance& m : s.instances) {
        CHECK(m.model == 0);
    }
    CHECK(s.instances[1].texture == 0U);
    CHECK(s.instances[2].texture == 0U);
    CHECK_FALSE(resolve_scene_path("C:\\models\\box.3d", dir).ok());
    CHECK_FALSE(resolve_scene_path("a/..", dir).ok());
}

TEST_CASE("parse: 90 nested groups parse and evaluate - the tree is stored in pre-order") {
    const fs::path dir = folder_with_box("deep");
    std::string body;
    for (int i = 0; i < 90; ++i) {
        body += "<group><transform><translate x=\"1\" y=\"0\" z=\"0\"/></transform>"
                "<models><model file=\"box.3d\"/></models>\n";
    }
    for (int i = 0; i < 90; ++i) {
        body += "</group>";
    }
    const Scene s = parse_ok(test::scene_text(body + "\n"), dir);
    REQUIRE(s.nodes.size() == 91);
    for (std::size_t i = 1; i < s.nodes.size(); ++i) {
        CHECK(s.nodes[i].parent == i - 1);
        CHECK(s.nodes[i].depth == i);
    }
    const Frame f = evaluate(s, 0.0);
    REQUIRE(f.draws.size() == 90);
    CHECK(test::origin_of(f.draws.back().world) == glm::vec3(90, 0, 0));
}

TEST_CASE("parse: siblings are stored after their elder sibling's whole subtree") {
    const fs::path dir = folder_with_box("preorder");
    const Scene s = parse_ok(test::scene_text("<group>\n<group/>\n</group>\n<group/>\n"), dir);
    REQUIRE(s.nodes.size() == 4);
    CHECK(s.nodes[1].parent == 0);
    CHECK(s.nodes[2].parent == 1);
    CHECK(s.nodes[3].parent == 0);
    CHECK(s.nodes[3].line == 11);
}

TEST_CASE("evaluate: camera matrices follow gluLookAt and gluPerspective") {
    const fs::path dir = folder_with_box("camera");
    std::string xml = "<world><window width=\"800\" height=\"400\"/><camera>"
                      "<position x=\"3\" y=\"2\" z=\"1\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>"
                      "<up x=\"0\" y=\"1\" z=\"0\"/><projection fov=\"45\" near=\"0.5\" "
                      "far=\"50\"/></camera><group/></world>";
    const Frame f = evaluate(parse_ok(xml, dir), 0.0);
    CHECK(f.camera.pose.position == glm::vec3(3, 2, 1));
    CHECK(f.camera.view == glm::lookAt(glm::vec3(3, 2, 1), glm::vec3(0), glm::vec3(0, 1, 0)));
    CHECK(f.camera.projection == glm::perspective(glm::radians(45.0F), 2.0F, 0.5F, 50.0F));
    // The view takes the look-at point onto the -Z axis.
    const glm::vec4 target = f.camera.view * glm::vec4(0, 0, 0, 1);
    CHECK(target.x == doctest::Approx(0.0).epsilon(1e-6));
    CHECK(target.y == doctest::Approx(0.0).epsilon(1e-6));
    CHECK(target.z == doctest::Approx(-std::sqrt(14.0)));
    CHECK_FALSE(f.lit);
    CHECK(f.global_ambient == glm::vec3(1));
    // A render target of another shape overrides the window's aspect.
    EvaluateOptions square;
    square.aspect = 1.0F;
    CHECK(evaluate(parse_ok(xml, dir), 0.0, square).camera.projection ==
          glm::perspective(glm::radians(45.0F), 1.0F, 0.5F, 50.0F));
}

TEST_CASE("evaluate: pure - a frame depends on t alone, and evaluate_into reuses its buffers") {
    const fs::path dir = folder_with_box("pure");
    const Scene s = parse_ok(
        test::scene_text("<transform><rotate time=\"3\" x=\"0\" y=\"1\" z=\"0\"/></transform>\n"
                         "<group><transform><translate time=\"5\" align=\"true\">"
                         "<point x=\"0\" y=\"0\" z=\"4\"/><point x=\"4\" y=\"1\" z=\"0\"/>"
                         "<point x=\"0\" y=\"0\" z=\"-4\"/><point x=\"-4\" y=\"10\" z=\"0\"/>"
                         "</translate></transform><models><model file=\"box.3d\"/></models>"
                         "</group>\n"),
        dir);
    const Frame direct = evaluate(s, 7.3);
    Frame reused;
    for (double t : {0.0, 1.0, 2.5, 100.0}) {
        evaluate_into(s, t, reused);
    }
    const auto* before = reused.draws.data();
    evaluate_into(s, 7.3, reused);
    CHECK(reused.draws.data() == before); // no reallocation
    REQUIRE(reused.draws.size() == direct.draws.size());
    CHECK(reused.draws[0].world == direct.draws[0].world);
    CHECK(reused.curve_points == direct.curve_points);
    CHECK(reused.node_world == direct.node_world);
    CHECK(reused.time == 7.3);
    // A different instant is a different frame (the test above cannot pass by doing nothing).
    CHECK(evaluate(s, 1.0).draws[0].world != direct.draws[0].world);
    // Curves can be left out.
    EvaluateOptions no_curves;
    no_curves.curves = false;
    CHECK(evaluate(s, 7.3, no_curves).curve_points.empty());
    CHECK(evaluate(s, 7.3).curves.size() == 1);
}

TEST_CASE("evaluate: no recursion - a hand-built chain of 100 000 nested groups") {
    // The XML parser stops at 100 levels, but Scene is a public value: evaluation itself must
    // cope with any depth (a recursive walk would overflow the stack here).
    Scene s;
    s.camera.position = {1, 1, 1};
    s.models.push_back(FileEntry{"box.3d", "box.3d", 1});
    constexpr std::uint32_t depth = 100000;
    for (std::uint32_t i = 0; i < depth; ++i) {
        Node n;
        n.parent = i == 0 ? no_parent : i - 1;
        n.depth = i;
        n.first_op = i;
        n.op_count = 1;
        n.instance_count = i == depth - 1 ? 1 : 0;
        s.nodes.push_back(n);
        s.ops.emplace_back(Translate{{1, 0, 0}});
    }
    s.instances.push_back(ModelInstance{});
    const Frame f = evaluate(s, 0.0);
    REQUIRE(f.draws.size() == 1);
    CHECK(test::origin_of(f.draws[0].world) == glm::vec3(float(depth), 0, 0));
    CHECK(f.draws[0].node == depth - 1);
}

TEST_CASE("parse: huge axes and directions are normalised exactly, not overflowed to 0 or NaN") {
    const fs::path dir = folder_with_box("huge-directions");
    const Scene s = parse_ok(
        test::scene_text("<transform>\n<rotate angle=\"90\" x=\"3e38\" y=\"0\" z=\"0\"/>\n"
                         "<rotate time=\"2\" x=\"-3e38\" y=\"3e38\" z=\"0\"/>\n"
                         "<rotate angle=\"10\" x=\"1e-45\" y=\"0\" z=\"0\"/>\n</transform>\n"
                         "<models><model file=\"box.3d\"/></models>\n",
                         "<lights>\n<light type=\"directional\" dirx=\"3e38\" diry=\"3e38\" "
                         "dirz=\"0\"/>\n<light type=\"spot\" posx=\"0\" posy=\"0\" posz=\"0\" "
                         "dirx=\"0\" diry=\"0\" dirz=\"-3.4e38\" cutoff=\"30\"/>\n</lights>\n"),
        dir);
    REQUIRE(s.ops.size() == 3);
    CHECK(std::get<Rotate>(s.ops[0]).axis == glm::vec3(1, 0, 0));
    CHECK(near(std::get<TimedRotate>(s.ops[1]).axis, glm::vec3(-0.70710678F, 0.70710678F, 0)));
    CHECK(std::get<Rotate>(s.ops[2]).axis == glm::vec3(1, 0, 0)); // a denormal axis too
    REQUIRE(s.lights.size() == 2);
    CHECK(near(s.lights[0].direction, glm::vec3(0.70710678F, 0.70710678F, 0)));
    CHECK(s.lights[1].direction == glm::vec3(0, 0, -1));
    // The frame is finite everywhere.
    const Frame f = evaluate(s, 0.5);
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            CHECK(std::isfinite(f.draws[0].world[c][r]));
        }
    }
}

TEST_CASE("parse: the number rule of every reader (geometry::parse_number)") {
    const fs::path dir = folder_with_box("number-rule");
    struct Row {
        const char* value;
        bool ok;
        float expected;
    };
    const Row rows[] = {
        {"+2", true, 2.0F},      {" -0.5 ", true, -0.5F}, {".5", true, 0.5F},
        {"5.", true, 5.0F},      {"1e-50", true, 0.0F},   {"-1e-50", true, -0.0F},
        {"1e-40", true, 1e-40F}, {"+-1", false, 0.0F},    {"--1", false, 0.0F},
        {"0x10", false, 0.0F},   {"1,5", false, 0.0F},    {"1e39", false, 0.0F},
        {"-inf", false, 0.0F},
    };
    for (const Row& row : rows) {
        INFO(row.value);
        const std::string xml = test::scene_text(
            std::string("<transform>\n<scale x=\"") + row.value +
            "\" y=\"1\" z=\"1\"/>\n</transform>\n<models><model file=\"box.3d\"/></models>\n");
        const LoadReport report = parse_scene(xml, dir / "n.xml");
        REQUIRE(report.ok() == row.ok);
        if (row.ok) {
            const float x = std::get<Scale>(report.scene->ops[0]).factors.x;
            CHECK(x == row.expected);
            CHECK(std::signbit(x) == std::signbit(row.expected));
        }
    }
}
