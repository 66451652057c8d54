// engine --inspect --pick X,Y end to end (OSMesa): at the projected centre of each sphere of the
// window scene (tests/data/window_test.xml) it names that sphere's group, model and XML line and
// a world point on its surface; on the background it prints null; bad pixels exit with 2.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec3.hpp>

#include <orrery/testing/run.hpp>

namespace {

const std::string engine = ORRERY_PROGRAM_ENGINE;
const std::string scene = ORRERY_WINDOW_SCENE;

orrery::testing::RunResult pick(const std::string& at, const std::string& size = {}) {
    std::vector<std::string> argv{engine, scene, "--inspect", "--pick", at};
    if (!size.empty()) {
        argv.insert(argv.end(), {"--size", size});
    }
    return orrery::testing::run_program(argv);
}

// The number after `"key": ` in a flat JSON object.
double number(const std::string& json, const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    REQUIRE_MESSAGE(at != std::string::npos, key << " missing in " << json);
    return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

glm::vec3 vector(const std::string& json, const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": [");
    REQUIRE_MESSAGE(at != std::string::npos, key << " missing in " << json);
    const char* p = json.c_str() + at + key.size() + 5;
    glm::vec3 v;
    char* end = nullptr;
    for (int i = 0; i < 3; ++i) {
        v[i] = std::strtof(p, &end);
        p = end + 1; // past the comma
    }
    return v;
}

// Where a world point lands in a width x height picture of the window scene (eye (0, 0, 5)
// looking at the origin, fov 60, near 1, far 100).
std::string pixel_of(glm::vec3 p, int width, int height) {
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    const glm::mat4 projection = glm::perspective(
        glm::radians(60.0f), static_cast<float>(width) / static_cast<float>(height), 1.0f, 100.0f);
    const glm::vec4 clip = projection * view * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const int x = static_cast<int>(std::floor((ndc.x * 0.5f + 0.5f) * static_cast<float>(width)));
    const int y = static_cast<int>(std::floor((0.5f - ndc.y * 0.5f) * static_cast<float>(height)));
    return std::to_string(x) + "," + std::to_string(y);
}

} // namespace

TEST_CASE("engine --pick at the projected centres of the spheres names them") {
    struct Sphere {
        glm::vec3 centre;
        int node;
        int line;
    };
    // Group 1 (<model> on line 21) at x = 2, group 2 (line 37) at x = -2; radius 1.
    for (const Sphere& s : {Sphere{{2, 0, 0}, 1, 21}, Sphere{{-2, 0, 0}, 2, 37}}) {
        for (const auto& [w, h] : {std::pair{640, 480}, std::pair{400, 250}}) {
            const std::string size = std::to_string(w) + "x" + std::to_string(h);
            const std::string at = pixel_of(s.centre, w, h);
            const auto r = pick(at, w == 640 ? std::string() : size);
            INFO("--pick " << at << " --size " << size << ": " << r.out << r.err);
            REQUIRE(r.status == 0);
            CHECK(number(r.out, "node") == s.node);
            CHECK(number(r.out, "line") == s.line);
            CHECK(r.out.find("\"model\": \"sphere.3d\"") != std::string::npos);
            // The surface point faces the eye: on the unit sphere, its z about 1 minus a little
            // for the off-axis view; the view depth is the eye's z (5) minus the point's.
            const glm::vec3 world = vector(r.out, "world");
            CHECK(glm::length(world - s.centre) == doctest::Approx(1.0).epsilon(0.02));
            CHECK(world.z > 0.8f);
            CHECK(number(r.out, "viewDepth") == doctest::Approx(5.0 - world.z).epsilon(0.001));
            const double depth = number(r.out, "depth");
            CHECK(depth > 0.0);
            CHECK(depth < 1.0);
        }
    }
}

TEST_CASE("engine --pick on the background prints null") {
    for (const std::string at : {"0,0", "639,479", "320,20"}) {
        const auto r = pick(at);
        INFO(at << ": " << r.err);
        CHECK(r.status == 0);
        CHECK(r.out == "null\n");
    }
}

TEST_CASE("engine --pick: a pixel outside the picture or a malformed one exits with 2") {
    for (const auto& [at, size] : {std::pair<std::string, std::string>{"640,0", ""},
                                   {"10,300", "320x240"},
                                   {"-1,5", ""},
                                   {"5", ""},
                                   {"a,b", ""},
                                   {"1,2,3", ""}}) {
        const auto r = pick(at, size);
        INFO(at << " " << size << ": " << r.err);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find("--pick") != std::string::npos);
    }
    const auto without_inspect = orrery::testing::run_program({engine, scene, "--pick", "1,1"});
    CHECK(without_inspect.status == 2);
    CHECK(without_inspect.err.find("--pick needs --inspect") != std::string::npos);
}
