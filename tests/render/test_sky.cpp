// The sky pass: each direction shows its cube face (or its place in an equirectangular image),
// decoded from sRGB; only the camera's rotation matters; it fills only what the meshes left empty
// and writes neither depth nor object ids; ViewOptions::sky switches it off; and a golden image of
// a sky behind a lit sphere; a still camera's sky is copied from a cached picture, unchanged.

#include "gl_fixture.hpp"
#include <orrery/testing/golden.hpp>

#include <cmath>

#include <orrery/geometry/primitives.hpp>
#include <orrery/render/color.hpp>
#include <orrery/render/pixel_probe.hpp>

using namespace orrery;
using namespace orrery::render;
using namespace orrery::render::testing;

namespace {

// An odd size, so that the centre pixel looks exactly along the view axis.
constexpr int size = 65;
constexpr int centre = size / 2;

Image solid(int side, Image::Pixel p) {
    Image image(side, side);
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            image.set(x, y, p);
        }
    }
    return image;
}

// Six faces of distinct display colours, +X -X +Y -Y +Z -Z.
const Image::Pixel face_colours[6] = {{200, 30, 30, 255},  {30, 200, 30, 255},
                                      {30, 30, 200, 255},  {200, 200, 30, 255},
                                      {30, 200, 200, 255}, {200, 30, 200, 255}};
std::vector<Image> solid_cube() {
    std::vector<Image> faces;
    for (const Image::Pixel& p : face_colours) {
        faces.push_back(solid(8, p));
    }
    return faces;
}

glm::vec3 linear(Image::Pixel p) {
    return srgb_to_linear(glm::vec3(p.r, p.g, p.b) / 255.0f);
}

FrameInput looking(glm::vec3 eye, glm::vec3 direction) {
    FrameInput frame;
    const glm::vec3 up = std::abs(direction.y) > 0.9f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    // The rotation made at the origin, then the translation: the same rotation for every eye,
    // to the bit.
    frame.camera.view =
        glm::lookAt(glm::vec3(0.0f), direction, up) * glm::translate(glm::mat4(1.0f), -eye);
    frame.camera.projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
    frame.clear_color = {0.0f, 0.0f, 0.0f, 1.0f};
    return frame;
}

void check_near(glm::vec4 actual, glm::vec3 expected, float tolerance) {
    CHECK(actual.r == doctest::Approx(expected.r).epsilon(tolerance));
    CHECK(actual.g == doctest::Approx(expected.g).epsilon(tolerance));
    CHECK(actual.b == doctest::Approx(expected.b).epsilon(tolerance));
}

const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

} // namespace

TEST_CASE("the cube sky shows each face along its axis, decoded from sRGB") {
    GlFixture gl(size);
    REQUIRE_FALSE(gl.renderer.has_sky());
    const std::vector<Image> faces = solid_cube();
    gl.renderer.set_sky(faces);
    REQUIRE(gl.renderer.has_sky());
    for (int i = 0; i < 6; ++i) {
        INFO("face " << i);
        const auto pixels = gl.render_hdr(looking({0, 0, 0}, axes[i]));
        // A solid face: every filtered sample is the colour itself (the RGBA16F target rounds to
        // 11 significant bits: 0.1 %).
        check_near(gl.hdr_at(pixels, centre, centre), linear(face_colours[i]), 0.002f);
    }
}

TEST_CASE("only the camera's rotation moves the sky") {
    GlFixture gl(size);
    const std::vector<Image> faces = solid_cube();
    gl.renderer.set_sky(faces);
    const glm::vec3 direction = glm::normalize(glm::vec3(1.0f, 0.4f, -0.7f));
    const auto at_origin = gl.render_hdr(looking({0, 0, 0}, direction));
    const auto far_away = gl.render_hdr(looking({250.0f, -40.0f, 13.0f}, direction));
    CHECK(at_origin == far_away);
    const auto turned = gl.render_hdr(looking({0, 0, 0}, -direction));
    CHECK(at_origin != turned);
}

TEST_CASE("the sky fills only what the meshes left, writing no depth and no ids") {
    GlFixture gl(size);
    const std::vector<Image> faces = solid_cube();
    gl.renderer.set_sky(faces);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 24, 16), "sphere");
    FrameInput frame = looking({0, 0, 0}, {0, 0, -1});
    Material m;
    m.diffuse = glm::vec3(0.0f);
    m.ambient = glm::vec3(0.0f);
    m.emissive = glm::vec3(0.25f, 0.5f, 0.75f);
    frame.draws.push_back({sphere, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -5)), m});
    auto target = RenderTarget::create({.width = size,
                                        .height = size,
                                        .colors = {ColorFormat::Rgba16F, ColorFormat::R32Ui},
                                        .label = "sky with ids"});
    REQUIRE(target.ok());
    REQUIRE(gl.renderer.render(frame, {}, *target).ok());
    const auto pixels = target->read_float(0);
    check_near(pixels[centre * size + centre], m.emissive, 0.002f); // the sphere in front
    const glm::vec4 corner = pixels[0];
    check_near(corner, linear(face_colours[5]), 0.002f); // -Z face around it
    const PixelSample sky = read_pixel_sample(*target, 1, 0, 0);
    CHECK(sky.object == no_object);
    CHECK(sky.depth == 1.0f);
    CHECK(read_pixel_sample(*target, 1, centre, centre).object == 1);

    ViewOptions no_sky;
    no_sky.sky = false;
    const auto without = gl.render_hdr(frame, no_sky);
    CHECK(without[0] == glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));

    gl.renderer.set_sky({});
    CHECK_FALSE(gl.renderer.has_sky());
    CHECK(gl.render_hdr(frame)[0] == glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

TEST_CASE("the equirectangular sky: longitude across, latitude down, -Z at the centre") {
    GlFixture gl(size);
    // 8 x 4 texels of distinct colours; looking through each texel's centre shows that texel.
    Image map(8, 4);
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 8; ++i) {
            map.set(i, j,
                    {static_cast<std::uint8_t>(20 + 30 * i), static_cast<std::uint8_t>(40 + 50 * j),
                     128, 255});
        }
    }
    const Image images[] = {map};
    gl.renderer.set_sky(images);
    const float pi = 3.14159265f;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 8; ++i) {
            const float lon = ((static_cast<float>(i) + 0.5f) / 8.0f - 0.5f) * 2.0f * pi;
            const float lat = (static_cast<float>(j) + 0.5f) / 4.0f * pi;
            const glm::vec3 d(std::sin(lat) * std::sin(lon), std::cos(lat),
                              -std::sin(lat) * std::cos(lon));
            INFO("texel " << i << ", " << j);
            const auto pixels = gl.render_hdr(looking({0, 0, 0}, d));
            check_near(gl.hdr_at(pixels, centre, centre), linear(map.at(i, j)), 0.01f);
        }
    }
}

TEST_CASE("set_sky refuses 2 images and unequal cube faces") {
    GlFixture gl(size);
    const Image two[] = {solid(4, {0, 0, 0, 255}), solid(4, {0, 0, 0, 255})};
    CHECK_THROWS_AS(gl.renderer.set_sky(two), PreconditionError);
    std::vector<Image> faces = solid_cube();
    faces[3] = solid(4, {0, 0, 0, 255});
    CHECK_THROWS_AS(gl.renderer.set_sky(faces), PreconditionError);
}

// Golden: a lit sphere against a cube sky of gradients, seen obliquely so three faces and two
// edges show. Thresholds as test_golden.cpp's (the same reasons: exact on one Mesa, a few edge
// pixels across versions): max 48, mean 0.5, at most 0.5 % of pixels off by more than 16.
TEST_CASE("golden: a sphere in front of a cube sky") {
    GlFixture gl(128);
    std::vector<Image> faces;
    for (int f = 0; f < 6; ++f) {
        Image face(32, 32);
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) {
                const auto base = face_colours[f];
                const float t = static_cast<float>(x + y) / 62.0f;
                face.set(x, y,
                         {static_cast<std::uint8_t>(base.r * (0.4f + 0.6f * t)),
                          static_cast<std::uint8_t>(base.g * (0.4f + 0.6f * t)),
                          static_cast<std::uint8_t>(base.b * (1.0f - 0.5f * t)), 255});
            }
        }
        faces.push_back(std::move(face));
    }
    gl.renderer.set_sky(faces);
    const MeshId sphere = gl.renderer.add_mesh(geometry::sphere(1.0f, 32, 16), "sphere");
    FrameInput frame;
    frame.camera.view = glm::lookAt(glm::vec3(3, 2, 4), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(glm::radians(70.0f), 1.0f, 0.5f, 50.0f);
    frame.directional_lights.push_back({{1, 1, 1}, {}});
    Material m;
    m.diffuse = glm::vec3(0.6f);
    m.ambient = glm::vec3(0.05f);
    m.specular = glm::vec3(0.5f);
    m.shininess = 24.0f;
    frame.draws.push_back({sphere, glm::mat4(1.0f), m});
    orrery::testing::check_golden(gl.render_image(frame),
                                  std::filesystem::path(ORRERY_SOURCE_DIR) /
                                      "tests/render/golden/sky_cube.png",
                                  {.max = 48, .mean = 0.5, .over_16 = 0.005},
                                  std::filesystem::path(ORRERY_TEST_OUTPUT_DIR) / "golden");
}

TEST_CASE("a still camera's sky comes from its cached picture, the same pixels as drawn") {
    // An equirectangular gradient (every pixel a different colour) behind a sphere: the copy
    // must match the drawn sky to the bit, around the sphere too.
    Image gradient(64, 32);
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 64; ++x) {
            gradient.set(x, y,
                         {static_cast<std::uint8_t>(x * 4), static_cast<std::uint8_t>(y * 8),
                          static_cast<std::uint8_t>(255 - x * 2), 255});
        }
    }
    const auto setup = [&](GlFixture& gl) {
        gl.renderer.set_sky(std::span(&gradient, 1));
        return gl.renderer.add_mesh(geometry::sphere(0.5f, 16, 8), "sphere");
    };
    GlFixture gl(size);
    const MeshId sphere = setup(gl);
    FrameInput frame = looking({0, 0, 0}, glm::normalize(glm::vec3(0.3f, 0.2f, -1.0f)));
    frame.draws.push_back(
        {sphere, glm::translate(glm::mat4(1.0f), glm::vec3(0.6f, 0.4f, -2.0f)), {}});
    frame.point_lights.push_back({{0, 2, 0}});
    const auto drawn = gl.render_hdr(frame);
    CHECK_FALSE(gl.renderer.stats().sky_cached); // first frame: drawn
    CHECK(gl.render_hdr(frame) == drawn);
    CHECK(gl.renderer.stats().sky_cached); // second: drawn into the cache, copied
    CHECK(gl.render_hdr(frame) == drawn);
    CHECK(gl.renderer.stats().sky_cached); // third: copied
    // The camera turns: drawn again, as a fresh renderer draws it.
    FrameInput turned = frame;
    turned.camera.view = glm::rotate(frame.camera.view, 0.2f, glm::vec3(0.0f, 1.0f, 0.0f));
    const auto moved = gl.render_hdr(turned);
    CHECK_FALSE(gl.renderer.stats().sky_cached);
    {
        GlFixture fresh(size); // current until it is gone
        (void)setup(fresh);
        CHECK(fresh.render_hdr(turned) == moved);
    }
    gl.context.make_current();
    // A new sky is never the old cache.
    const auto again = gl.render_hdr(turned);
    CHECK(gl.renderer.stats().sky_cached);
    CHECK(again == moved);
    const std::vector<Image> faces = solid_cube();
    gl.renderer.set_sky(faces);
    const auto cube = gl.render_hdr(turned);
    CHECK_FALSE(gl.renderer.stats().sky_cached);
    CHECK(cube != moved);
}
