#include <orrery/demo/belt.hpp>
#include <orrery/demo/procedural.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>

using namespace orrery::demo;

namespace {

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
        ++n;
    }
    return n;
}

} // namespace

TEST_CASE(
    "the asteroid belt has one group per rock, all drawing the one mesh, inside the annulus") {
    BeltOptions options;
    options.rocks = 300;
    const std::string xml = asteroid_belt_xml(options, 4);
    CHECK(count(xml, "<group>") == 300);
    CHECK(count(xml, "</group>") == 300);
    CHECK(count(xml, "<model file=\"asteroid.3d\">") == 300);
    CHECK(count(xml, "\n    <group>") == 299); // every line indented by 4 (the first has no \n)

    // Every rock's centre lies in the annulus and within the belt's thickness.
    static const std::regex translate(
        R"re(<translate x="(-?[0-9.]+)" y="(-?[0-9.]+)" z="(-?[0-9.]+)"/>)re");
    int checked = 0;
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), translate);
         it != std::sregex_iterator(); ++it) {
        const double x = std::stod((*it)[1]);
        const double y = std::stod((*it)[2]);
        const double z = std::stod((*it)[3]);
        const double r = std::sqrt(x * x + z * z);
        CHECK(r >= options.inner_radius - 0.002);
        CHECK(r <= options.outer_radius + 0.002);
        CHECK(std::abs(y) <= options.thickness + 0.001);
        ++checked;
    }
    CHECK(checked == 300);
}

TEST_CASE("the asteroid belt is the same for the same seed and different for another") {
    BeltOptions a;
    a.rocks = 50;
    BeltOptions b = a;
    b.seed = a.seed + 1;
    CHECK(asteroid_belt_xml(a, 0) == asteroid_belt_xml(a, 0));
    CHECK(asteroid_belt_xml(a, 0) != asteroid_belt_xml(b, 0));
    BeltOptions bad = a;
    bad.outer_radius = bad.inner_radius;
    CHECK_THROWS_AS((void)asteroid_belt_xml(bad, 0), orrery::PreconditionError);
}

TEST_CASE("the template's marker is replaced by the belt, indented like the marker") {
    const std::string text = "<world>\n  <group>\n      <!-- @asteroid-belt@ -->\n  </group>\n"
                             "  <texture file=\"sun.png\" />\n  <skybox file=\"stars.png\" />\n"
                             "</world>\n";
    BeltOptions belt;
    belt.rocks = 3;
    auto out = expand_template(text, "t.xml", belt, "");
    REQUIRE(out.ok());
    CHECK(out->find("@asteroid-belt@") == std::string::npos);
    CHECK(count(*out, "\n      <group><transform>") == 3);
    CHECK(out->find("  </group>\n  <texture file=\"sun.png\" />") != std::string::npos);

    auto renamed = expand_template(text, "t.xml", belt, "-procedural");
    REQUIRE(renamed.ok());
    CHECK(count(*renamed, "<texture file=\"asteroid-procedural.png\"/>") == 3);
    CHECK(renamed->find("<texture file=\"sun-procedural.png\" />") != std::string::npos);
    CHECK(renamed->find("\"sun.png\"") == std::string::npos);
    CHECK(renamed->find("<skybox file=\"stars-procedural.png\" />") != std::string::npos);
}

TEST_CASE("a template without the marker, or with two, is refused with its name") {
    BeltOptions belt;
    auto missing = expand_template("<world/>", "demo.xml", belt, "");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().file == "demo.xml");
    CHECK(missing.error().message.find("missing") != std::string::npos);
    const std::string twice = std::string(belt_marker) + "\n" + std::string(belt_marker) + "\n";
    auto doubled = expand_template(twice, "demo.xml", belt, "");
    REQUIRE_FALSE(doubled.ok());
    CHECK(doubled.error().message.find("twice") != std::string::npos);
}

TEST_CASE("procedural textures are deterministic, opaque and seamless at the date line") {
    for (const std::string& name : procedural_texture_names()) {
        CAPTURE(name);
        const auto image = procedural_texture(name, 64, 32);
        REQUIRE(image.width == 64);
        REQUIRE(image.height == 32);
        CHECK(image == procedural_texture(name, 64, 32));
        // The first and last columns are neighbours on the sphere: they differ no more than two
        // neighbouring columns elsewhere typically do (sum over rows, all channels).
        long seam = 0;
        long inside = 0;
        bool opaque = true;
        for (int y = 0; y < 32; ++y) {
            const auto a = image.at(63, y);
            const auto b = image.at(0, y);
            const auto c = image.at(31, y);
            const auto d = image.at(32, y);
            seam += std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
            inside += std::abs(c.r - d.r) + std::abs(c.g - d.g) + std::abs(c.b - d.b);
            opaque = opaque && a.a == 255;
        }
        CHECK(opaque);
        CHECK(seam <= 2 * inside + 32 * 3 * 4);
    }
    CHECK(procedural_texture("earth", 64, 32) != procedural_texture("mars", 64, 32));
    CHECK_THROWS_AS((void)procedural_texture("pluto", 64, 32), orrery::PreconditionError);
}

TEST_CASE("resample averages 2x2 blocks when halving and keeps flat images flat") {
    orrery::render::Image source(4, 2);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 4; ++x) {
            source.set(x, y, {static_cast<std::uint8_t>(x < 2 ? 0 : 200), 100, 50, 255});
        }
    }
    const auto half = resample(source, 2, 1);
    CHECK(half.at(0, 0) == orrery::render::Image::Pixel{0, 100, 50, 255});
    CHECK(half.at(1, 0) == orrery::render::Image::Pixel{200, 100, 50, 255});
    const auto big = resample(half, 7, 3);
    CHECK(big.at(3, 1).g == 100);
    CHECK(big.at(3, 1).b == 50);
}

TEST_CASE("the star field is a night sky: dark, with stars, and the same for the same arguments") {
    const auto sky = star_field(256, 128, 800, 7);
    REQUIRE(sky.width == 256);
    REQUIRE(sky.height == 128);
    CHECK(sky.rgba == star_field(256, 128, 800, 7).rgba);
    CHECK(sky.rgba != star_field(256, 128, 800, 8).rgba);
    int dark = 0;
    int stars = 0;
    for (int y = 0; y < sky.height; ++y) {
        for (int x = 0; x < sky.width; ++x) {
            const auto p = sky.at(x, y);
            dark += (p.r < 40 && p.g < 40 && p.b < 40) ? 1 : 0;
            stars += (p.r > 100 || p.g > 100 || p.b > 100) ? 1 : 0;
            CHECK(p.a == 255);
        }
    }
    // Most of the sky is dark; every star lights at least one pixel above 0.15 * 255 = 38, and
    // stars that land on one pixel or in the band merge, so between a quarter of them and all
    // of them (plus the bright ones' crosses) stand out.
    CHECK(dark > sky.width * sky.height * 8 / 10);
    const auto brighter_than = [&](int level) {
        int n = 0;
        for (std::size_t i = 0; i < sky.rgba.size(); i += 4) {
            n += sky.rgba[i] > level ? 1 : 0;
        }
        return n;
    };
    CHECK(brighter_than(36) >= 200);
    CHECK(brighter_than(36) <= 800 * 5);
    CHECK(stars >= 10); // a few bright ones
    CHECK(star_field(8, 4, 0).rgba.size() == 8 * 4 * 4);
    CHECK_THROWS_AS((void)star_field(4, 4, 10), orrery::PreconditionError);
}
