// The 17 official course scenes: every one parses, and the ones with a checkable meaning mean it.
#include <orrery/scene/curve.hpp>
#include <orrery/scene/frame.hpp>
#include <orrery/scene/scene.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "helpers.hpp"

using namespace orrery::scene;
namespace fs = std::filesystem;

namespace {

const fs::path conformance_dir{ORRERY_CONFORMANCE_DIR};

constexpr std::array official_scenes = {
    "phase1/test_1_1.xml", "phase1/test_1_2.xml", "phase1/test_1_3.xml", "phase1/test_1_4.xml",
    "phase1/test_1_5.xml", "phase2/test_2_1.xml", "phase2/test_2_2.xml", "phase2/test_2_3.xml",
    "phase2/test_2_4.xml", "phase3/test_3_1.xml", "phase3/test_3_2.xml", "phase4/test_4_1.xml",
    "phase4/test_4_2.xml", "phase4/test_4_3.xml", "phase4/test_4_4.xml", "phase4/test_4_5.xml",
    "phase4/test_4_6.xml"};

// The files the official scenes name. The models are generated (none ship with the course) and
// load_scene() only checks existence, so a staging folder with empty placeholders stands in.
constexpr std::array referenced_files = {"plane_2_3.3d",    "box_2_3.3d",      "sphere_1_10_10.3d",
                                         "sphere_1_8_8.3d", "cone_1_2_4_3.3d", "bezier_10.3d",
                                         "relva.jpg",       "cone.jpg",        "earth.jpg",
                                         "teapot.jpg",      "box.jpg"};

bool have_conformance() {
    if (fs::is_directory(conformance_dir / "phase1")) {
        return true;
    }
    MESSAGE("skipped: the course's conformance scenes are not at ORRERY_CONFORMANCE_DIR = "
            << conformance_dir.string());
    return false;
}

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Parses an official scene as if it sat in a folder with its models: the official bytes, a
// staging folder for the placeholder files.
Scene load_official(const std::string& name) {
    const fs::path staging = fs::path(ORRERY_TEST_OUTPUT_DIR) / "conformance-staging";
    for (const char* f : referenced_files) {
        if (!fs::exists(staging / f)) {
            test::touch(staging / f);
        }
    }
    const std::string text = read_all(conformance_dir / name);
    REQUIRE_MESSAGE(!text.empty(), "cannot read " << (conformance_dir / name).string());
    LoadReport report = parse_scene(text, staging / fs::path(name).filename());
    for (const auto& e : report.errors) {
        FAIL_CHECK(e.describe());
    }
    REQUIRE(report.ok());
    return std::move(*report.scene);
}

bool near(glm::vec3 a, glm::vec3 b, float tol = 1e-4F) {
    return glm::length(a - b) <= tol;
}

glm::vec3 rotate_y(glm::vec3 p, double degrees) {
    const double r = degrees * std::numbers::pi / 180.0;
    const auto c = static_cast<float>(std::cos(r));
    const auto s = static_cast<float>(std::sin(r));
    return {c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
}

} // namespace

TEST_CASE("conformance: all 17 official scenes parse") {
    if (!have_conformance()) {
        return;
    }
    for (const char* name : official_scenes) {
        CAPTURE(name);
        const Scene s = load_official(name);
        CHECK(s.window.width == 512);
        CHECK(s.window.height == 512);
        CHECK_FALSE(s.nodes.empty());
        CHECK_FALSE(s.instances.empty());
        // Phases 1-3 have no <lights> and are unlit; phase 4 is lit.
        CHECK(s.lit == (std::string(name).rfind("phase4", 0) == 0));
    }
}

TEST_CASE("conformance: test_1_5 has two models in one group - test_1_4 keeps far = 3.5") {
    if (!have_conformance()) {
        return;
    }
    const Scene five = load_official("phase1/test_1_5.xml");
    REQUIRE(five.instances.size() == 2);
    CHECK(five.models[five.instances[0].model].file == "plane_2_3.3d");
    CHECK(five.models[five.instances[1].model].file == "sphere_1_10_10.3d");
    const Scene four = load_official("phase1/test_1_4.xml");
    CHECK(four.camera.z_far == 3.5F);
    CHECK(load_official("phase1/test_1_2.xml").camera.fov_degrees == 20.0F);
}

TEST_CASE("conformance: test_2_4's seven boxes lie on a circle of radius 3.5 at 45 degree steps") {
    if (!have_conformance()) {
        return;
    }
    const Scene s = load_official("phase2/test_2_4.xml");
    REQUIRE(s.models.size() == 1); // one file, loaded once, used seven times
    const Frame f = evaluate(s, 0.0);
    REQUIRE(f.draws.size() == 7);
    for (std::size_t k = 0; k < 7; ++k) {
        const glm::vec3 p = test::origin_of(f.draws[k].world);
        CAPTURE(k);
        CHECK(p.y == doctest::Approx(1.0)); // the parent's translate (0, 1, 0)
        CHECK(std::hypot(p.x, p.z) == doctest::Approx(3.5));
        CHECK(near(p, glm::vec3(0, 1, 0) + rotate_y({3.5F, 0, 0}, 45.0 * double(k + 1))));
    }
}

TEST_CASE("conformance: test_2_3's siblings do not leak transforms") {
    if (!have_conformance()) {
        return;
    }
    const Frame f = evaluate(load_official("phase2/test_2_3.xml"), 0.0);
    REQUIRE(f.draws.size() == 3);
    CHECK(near(test::origin_of(f.draws[0].world), {0, 0.75F, 0})); // body
    CHECK(near(test::origin_of(f.draws[1].world), {0, 1.75F, 0})); // head
    CHECK(near(test::origin_of(f.draws[2].world), {0, 1.75F, 0})); // nose
    // The nose: rotate 90° about X after scaling (0.1, 0.3, 0.1): its +Y axis (the cone's height)
    // points along +Z, scaled by 0.3.
    CHECK(near(glm::vec3(f.draws[2].world[1]), {0, 0, 0.3F}));
    CHECK(near(glm::vec3(f.draws[1].world[0]), {0.25F, 0, 0}));
}

TEST_CASE("conformance: test_4_3's box sits at world (0.5, 0.2, -0.5)") {
    if (!have_conformance()) {
        return;
    }
    const Scene s = load_official("phase4/test_4_3.xml");
    const Frame f = evaluate(s, 0.0);
    REQUIRE(f.draws.size() == 5);
    CHECK(s.models[f.draws[4].model].file == "box_2_3.3d");
    CHECK(near(test::origin_of(f.draws[4].world), {0.5F, 0.2F, -0.5F}));
    CHECK(near(test::origin_of(f.draws[1].world), {-0.5F, 0.0F, -0.5F})); // cone
    CHECK(near(test::origin_of(f.draws[2].world), {0.5F, 0.2F, 0.5F}));   // sphere
    // Materials: 0-255 divided by 255, shininess as written.
    CHECK(f.draws[4].material.diffuse == glm::vec3(0.0F, 87.0F / 255.0F, 184.0F / 255.0F));
    CHECK(f.draws[4].material.specular == glm::vec3(1.0F));
    CHECK(f.draws[4].material.shininess == 128.0F);
    REQUIRE(f.lights.size() == 2);
    CHECK(f.lights[0].type == LightType::Point);
    CHECK(f.lights[0].position == glm::vec3(2, 2, -2));
}

TEST_CASE("conformance: phase 4 lights and the default material") {
    if (!have_conformance()) {
        return;
    }
    const Scene one = load_official("phase4/test_4_1.xml");
    REQUIRE(one.lights.size() == 1);
    CHECK(one.lights[0].type == LightType::Directional);
    CHECK(near(one.lights[0].direction, glm::normalize(glm::vec3(1, 0.7F, 0.5F))));
    CHECK(one.instances[0].material.diffuse == glm::vec3(200.0F / 255, 200.0F / 255, 0));
    const Scene two = load_official("phase4/test_4_2.xml");
    CHECK(two.instances[0].material.emissive == glm::vec3(1, 0, 0));
    const Scene spot = load_official("phase4/test_4_5.xml");
    REQUIRE(spot.lights.size() == 1);
    CHECK(spot.lights[0].type == LightType::Spot);
    CHECK(spot.lights[0].cutoff_degrees == 10.0F);
    CHECK(spot.lights[0].outer_cutoff_degrees == 10.0F); // hard edge by default
    CHECK(near(spot.lights[0].direction, glm::normalize(glm::vec3(0, -2, -4))));
    const Scene textured = load_official("phase4/test_4_6.xml");
    REQUIRE(textured.textures.size() == 5);
    CHECK(textured.textures[0].file == "relva.jpg");
    for (const ModelInstance& m : textured.instances) {
        CHECK(m.texture.has_value());
        CHECK(m.material == Material{}); // no <color>: the course's defaults
    }
    CHECK(Material{}.diffuse == glm::vec3(200.0F / 255.0F));
    CHECK(Material{}.ambient == glm::vec3(50.0F / 255.0F));
}

TEST_CASE("conformance: test_3_1's teapot passes through the control points at the right times") {
    if (!have_conformance()) {
        return;
    }
    const Scene s = load_official("phase3/test_3_1.xml");
    const std::array<glm::vec3, 4> points = {glm::vec3(0, 0, 4), glm::vec3(4, 0, 0),
                                             glm::vec3(0, 0, -4), glm::vec3(-4, 10, 0)};
    for (int lap = 0; lap < 2; ++lap) {
        for (int k = 0; k < 4; ++k) {
            // The loop takes 10 s over 4 points: P[k] at t = 2.5 k (+ 10 per lap). The outer
            // group turns once every 3 s about Y; the inner rotate and scale act after the
            // translate, so they do not move the teapot's origin.
            const double t = 2.5 * k + 10.0 * lap;
            const Frame f = evaluate(s, t);
            REQUIRE(f.draws.size() == 1);
            const double outer = 360.0 * (t / 3.0 - std::floor(t / 3.0));
            CAPTURE(t);
            CHECK(near(test::origin_of(f.draws[0].world), rotate_y(points[std::size_t(k)], outer)));
        }
    }
}

TEST_CASE("conformance: test_3_1's aligned frame is orthonormal and right-handed") {
    if (!have_conformance()) {
        return;
    }
    const Scene s = load_official("phase3/test_3_1.xml");
    const auto& curve = std::get<CurveTranslate>(s.ops[s.nodes[1].first_op]);
    CHECK(curve.align);
    CHECK(curve.period_seconds == 10.0);
    for (double t = 0.0; t < 10.0; t += 0.37) {
        const Frame f = evaluate(s, t);
        // world = Ry(outer) · T(p) · A · Rx(-90°) · S(0.5): without the scale, a pure rotation.
        const glm::mat3 r = glm::mat3(f.draws[0].world) / 0.5F;
        CAPTURE(t);
        for (int i = 0; i < 3; ++i) {
            CHECK(glm::length(r[i]) == doctest::Approx(1.0).epsilon(1e-5));
            for (int j = i + 1; j < 3; ++j) {
                CHECK(glm::dot(r[i], r[j]) == doctest::Approx(0.0).epsilon(1e-5));
            }
        }
        CHECK(glm::determinant(r) == doctest::Approx(1.0).epsilon(1e-5));
        // The align frame's X axis follows the tangent of the loop.
        const glm::mat4 local = op_matrix(curve, t);
        const glm::vec3 tangent = catmull_rom_loop(curve.points, t / 10.0).derivative;
        CHECK(near(glm::vec3(local[0]), glm::normalize(tangent), 1e-5F));
    }
    // The curve is reported in world space under the outer rotation.
    const Frame f = evaluate(s, 0.75); // outer group at 90°
    REQUIRE(f.curves.size() == 1);
    CHECK(f.curves[0].count == 100);
    CHECK(near(f.curve_points[f.curves[0].first], rotate_y(curve.points[0], 90.0)));
}
