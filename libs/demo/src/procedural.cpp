#include <orrery/demo/procedural.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include <orrery/geometry/result.hpp>

namespace orrery::demo {

namespace {

constexpr float pi = 3.14159265358979f;

// Integer hash of a lattice point (a 32-bit avalanche of its coordinates and the seed): the noise
// must not depend on the standard library's random engines, whose distributions vary by vendor.
float lattice(int x, int y, int z, std::uint32_t seed) {
    std::uint32_t h = seed;
    for (std::uint32_t v : {static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
                            static_cast<std::uint32_t>(z)}) {
        h ^= v + 0x9e3779b9u + (h << 6) + (h >> 2);
        h *= 0x85ebca6bu;
        h ^= h >> 13;
    }
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return static_cast<float>(h & 0xffffffu) / static_cast<float>(0xffffff);
}

float smooth(float t) {
    return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

// Value noise in [0, 1]: trilinear interpolation of hashed lattice values with a quintic fade.
float value_noise(glm::vec3 p, std::uint32_t seed) {
    const glm::vec3 f = glm::floor(p);
    const glm::vec3 t = p - f;
    const int x = static_cast<int>(f.x);
    const int y = static_cast<int>(f.y);
    const int z = static_cast<int>(f.z);
    const float u = smooth(t.x);
    const float v = smooth(t.y);
    const float w = smooth(t.z);
    auto at = [&](int dx, int dy, int dz) { return lattice(x + dx, y + dy, z + dz, seed); };
    const float x00 = glm::mix(at(0, 0, 0), at(1, 0, 0), u);
    const float x10 = glm::mix(at(0, 1, 0), at(1, 1, 0), u);
    const float x01 = glm::mix(at(0, 0, 1), at(1, 0, 1), u);
    const float x11 = glm::mix(at(0, 1, 1), at(1, 1, 1), u);
    return glm::mix(glm::mix(x00, x10, v), glm::mix(x01, x11, v), w);
}

// Fractal sum of octaves, normalised back to [0, 1].
float fbm(glm::vec3 p, int octaves, std::uint32_t seed) {
    float sum = 0.0f;
    float amplitude = 0.5f;
    float total = 0.0f;
    for (int i = 0; i < octaves; ++i) {
        sum += amplitude * value_noise(p, seed + static_cast<std::uint32_t>(i) * 101u);
        total += amplitude;
        p = p * 2.03f + glm::vec3(17.1f, 3.7f, 9.2f);
        amplitude *= 0.5f;
    }
    return sum / total;
}

// Ridged noise: sharp creases where the noise crosses 0.5 (crater rims, cracks).
float ridged(glm::vec3 p, int octaves, std::uint32_t seed) {
    return 1.0f - std::abs(2.0f * fbm(p, octaves, seed) - 1.0f);
}

struct Stop {
    float at;
    glm::vec3 colour;
};

glm::vec3 gradient(std::initializer_list<Stop> stops, float t) {
    const Stop* previous = stops.begin();
    if (t <= previous->at) {
        return previous->colour;
    }
    for (const Stop& s : stops) {
        if (t <= s.at) {
            return glm::mix(previous->colour, s.colour, (t - previous->at) / (s.at - previous->at));
        }
        previous = &s;
    }
    return previous->colour;
}

glm::vec3 rgb(int r, int g, int b) {
    return glm::vec3(r, g, b) / 255.0f;
}

// A point on the unit sphere and its latitude, for texture coordinate (u, v).
struct Surface {
    glm::vec3 p;
    float latitude; // radians, +pi/2 at the north pole (v = 0)
    float longitude;
};

using Recipe = std::function<glm::vec3(const Surface&)>;

glm::vec3 rocky(const Surface& s, glm::vec3 dark, glm::vec3 light, float scale,
                std::uint32_t seed) {
    const float base = fbm(s.p * scale, 6, seed);
    const float rims = ridged(s.p * scale * 2.0f, 4, seed + 7u);
    return gradient({{0.25f, dark}, {0.75f, light}}, base * 0.8f + rims * 0.3f - 0.05f);
}

glm::vec3 banded(const Surface& s, std::initializer_list<Stop> palette, float bands, float warp,
                 std::uint32_t seed) {
    const float turbulence = fbm(s.p * glm::vec3(3.0f, 1.0f, 3.0f) * 2.0f, 5, seed);
    const float t = 0.5f + 0.5f * std::sin(s.latitude * bands + warp * (turbulence - 0.5f) * 6.0f);
    return gradient(palette, t * 0.85f + 0.15f * fbm(s.p * 8.0f, 3, seed + 3u));
}

glm::vec3 polar_caps(const Surface& s, glm::vec3 c, float from_degrees, std::uint32_t seed) {
    const float edge = from_degrees * pi / 180.0f + 0.08f * (fbm(s.p * 6.0f, 3, seed) - 0.5f);
    const float ice = glm::smoothstep(edge - 0.03f, edge + 0.03f, std::abs(s.latitude));
    return glm::mix(c, glm::vec3(0.93f, 0.95f, 0.97f), ice);
}

// A dark or coloured oval storm centred at (latitude, longitude) in radians.
glm::vec3 storm(const Surface& s, glm::vec3 c, glm::vec3 colour, float latitude, float longitude,
                glm::vec2 radii) {
    float dl = s.longitude - longitude;
    dl = std::remainder(dl, 2.0f * pi);
    const glm::vec2 d{dl / radii.x, (s.latitude - latitude) / radii.y};
    return glm::mix(c, colour, 1.0f - glm::smoothstep(0.6f, 1.0f, glm::length(d)));
}

const std::map<std::string, Recipe, std::less<>>& recipes() {
    static const std::map<std::string, Recipe, std::less<>> table = {
        {"sun",
         [](const Surface& s) {
             const float t = fbm(s.p * 5.0f, 6, 1u) * 0.7f + ridged(s.p * 9.0f, 3, 2u) * 0.3f;
             return gradient({{0.3f, rgb(230, 110, 20)},
                              {0.55f, rgb(255, 190, 60)},
                              {0.8f, rgb(255, 240, 170)}},
                             t);
         }},
        {"mercury",
         [](const Surface& s) { return rocky(s, rgb(70, 66, 62), rgb(175, 168, 160), 5.0f, 10u); }},
        {"venus",
         [](const Surface& s) {
             return banded(s, {{0.0f, rgb(200, 160, 95)}, {1.0f, rgb(240, 220, 170)}}, 5.0f, 1.5f,
                           20u);
         }},
        {"earth",
         [](const Surface& s) {
             const float h = fbm(s.p * 1.8f, 7, 30u);
             glm::vec3 c = h > 0.53f
                               ? gradient({{0.53f, rgb(70, 120, 50)},
                                           {0.62f, rgb(120, 130, 60)},
                                           {0.70f, rgb(150, 120, 80)}},
                                          h)
                               : gradient({{0.3f, rgb(10, 30, 90)}, {0.53f, rgb(30, 80, 160)}}, h);
             c = polar_caps(s, c, 68.0f, 31u);
             const float clouds = glm::smoothstep(0.55f, 0.75f, fbm(s.p * 4.0f, 5, 32u));
             return glm::mix(c, glm::vec3(0.95f), clouds * 0.7f);
         }},
        {"moon",
         [](const Surface& s) {
             glm::vec3 c = rocky(s, rgb(95, 95, 95), rgb(200, 200, 195), 6.0f, 40u);
             const float mare = glm::smoothstep(0.5f, 0.6f, fbm(s.p * 1.5f, 4, 41u));
             return glm::mix(c, c * 0.55f, mare);
         }},
        {"mars",
         [](const Surface& s) {
             glm::vec3 c = rocky(s, rgb(120, 50, 25), rgb(215, 120, 70), 3.0f, 50u);
             const float dark = glm::smoothstep(0.55f, 0.65f, fbm(s.p * 2.0f, 5, 51u));
             c = glm::mix(c, c * 0.6f, dark);
             return polar_caps(s, c, 75.0f, 52u);
         }},
        {"phobos",
         [](const Surface& s) { return rocky(s, rgb(60, 52, 45), rgb(140, 120, 100), 4.0f, 60u); }},
        {"deimos",
         [](const Surface& s) { return rocky(s, rgb(80, 70, 60), rgb(170, 150, 125), 4.0f, 61u); }},
        {"jupiter",
         [](const Surface& s) {
             glm::vec3 c = banded(s,
                                  {{0.0f, rgb(150, 100, 70)},
                                   {0.45f, rgb(200, 160, 120)},
                                   {0.7f, rgb(235, 220, 195)},
                                   {1.0f, rgb(245, 235, 215)}},
                                  16.0f, 0.6f, 70u);
             return storm(s, c, rgb(190, 90, 60), -0.38f, 1.0f, {0.28f, 0.12f});
         }},
        {"io",
         [](const Surface& s) {
             glm::vec3 c = rocky(s, rgb(200, 160, 50), rgb(245, 230, 120), 4.0f, 80u);
             const float spots = glm::smoothstep(0.66f, 0.72f, fbm(s.p * 7.0f, 4, 81u));
             return glm::mix(c, rgb(90, 50, 20), spots);
         }},
        {"europa",
         [](const Surface& s) {
             glm::vec3 c = gradient({{0.3f, rgb(200, 185, 160)}, {0.8f, rgb(240, 235, 225)}},
                                    fbm(s.p * 4.0f, 5, 90u));
             const float lines = glm::smoothstep(0.9f, 0.97f, ridged(s.p * 3.0f, 4, 91u));
             return glm::mix(c, rgb(140, 80, 50), lines * 0.8f);
         }},
        {"ganymede",
         [](const Surface& s) {
             return rocky(s, rgb(85, 80, 75), rgb(190, 180, 165), 3.5f, 100u);
         }},
        {"callisto",
         [](const Surface& s) {
             return rocky(s, rgb(50, 45, 40), rgb(140, 125, 105), 6.0f, 110u);
         }},
        {"saturn",
         [](const Surface& s) {
             return banded(s,
                           {{0.0f, rgb(190, 160, 110)},
                            {0.5f, rgb(225, 200, 150)},
                            {1.0f, rgb(240, 225, 185)}},
                           22.0f, 0.6f, 120u);
         }},
        {"titan",
         [](const Surface& s) {
             return banded(s, {{0.0f, rgb(190, 130, 50)}, {1.0f, rgb(225, 170, 80)}}, 4.0f, 0.8f,
                           130u);
         }},
        {"uranus",
         [](const Surface& s) {
             return banded(s, {{0.0f, rgb(150, 205, 215)}, {1.0f, rgb(185, 230, 235)}}, 10.0f, 0.4f,
                           140u);
         }},
        {"neptune",
         [](const Surface& s) {
             glm::vec3 c = banded(s, {{0.0f, rgb(40, 70, 180)}, {1.0f, rgb(90, 130, 225)}}, 12.0f,
                                  0.8f, 150u);
             return storm(s, c, rgb(25, 35, 110), -0.35f, 2.0f, {0.22f, 0.1f});
         }},
        {"triton",
         [](const Surface& s) {
             return rocky(s, rgb(170, 150, 140), rgb(235, 220, 215), 5.0f, 160u);
         }},
        {"asteroid",
         [](const Surface& s) {
             return rocky(s, rgb(55, 50, 45), rgb(150, 135, 115), 3.0f, 170u);
         }},
        {"comet",
         [](const Surface& s) {
             return gradient({{0.3f, rgb(150, 175, 200)}, {0.8f, rgb(235, 245, 255)}},
                             fbm(s.p * 5.0f, 5, 180u));
         }},
        // Saturn's ring is a flattened torus. Its v runs around the tube from the outer equator
        // (v = 0) over the top to the inner one (v = 1/2) and back, so the distance across the
        // ring is (1 + cos 2 pi v) / 2: 1 at the outer edge, 0 at the inner. Image row q = 1 - v.
        {"saturn_ring",
         [](const Surface& s) {
             const float q = 0.5f - s.latitude / pi;
             const float across = 0.5f + 0.5f * std::cos(2.0f * pi * q);
             const float bands = 0.5f + 0.5f * std::sin(across * 60.0f) * std::sin(across * 23.0f);
             const float gap = 1.0f - glm::smoothstep(0.0f, 0.03f, std::abs(across - 0.7f));
             const glm::vec3 c =
                 gradient({{0.0f, rgb(150, 130, 100)}, {1.0f, rgb(230, 210, 170)}}, bands);
             return glm::mix(c, rgb(30, 25, 20), gap);
         }},
    };
    return table;
}

} // namespace

const std::vector<std::string>& procedural_texture_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const auto& [name, recipe] : recipes()) {
            out.push_back(name);
        }
        return out;
    }();
    return names;
}

render::Image procedural_texture(std::string_view name, int width, int height) {
    const auto found = recipes().find(name);
    if (found == recipes().end()) {
        throw PreconditionError("demo::procedural_texture(): unknown texture '" +
                                std::string(name) + "'");
    }
    if (width < 8 || height < 4) {
        throw PreconditionError(
            "demo::procedural_texture(): expected a size of at least 8x4, got " +
            std::to_string(width) + "x" + std::to_string(height));
    }
    render::Image image(width, height);
    for (int y = 0; y < height; ++y) {
        const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
        const float latitude = pi * (0.5f - v);
        for (int x = 0; x < width; ++x) {
            const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
            const float longitude = 2.0f * pi * u;
            const Surface s{{std::cos(latitude) * std::cos(longitude), std::sin(latitude),
                             std::cos(latitude) * std::sin(longitude)},
                            latitude,
                            longitude};
            const glm::vec3 c = glm::clamp(found->second(s), 0.0f, 1.0f) * 255.0f + 0.5f;
            image.set(x, y,
                      {static_cast<std::uint8_t>(c.r), static_cast<std::uint8_t>(c.g),
                       static_cast<std::uint8_t>(c.b), 255});
        }
    }
    return image;
}

render::Image star_field(int width, int height, int stars, std::uint32_t seed) {
    if (width < 8 || height < 4 || stars < 0) {
        throw PreconditionError(
            "demo::star_field(): expected width >= 8, height >= 4, stars >= 0, got " +
            std::to_string(width) + "x" + std::to_string(height) + ", " + std::to_string(stars));
    }
    const auto w = static_cast<std::size_t>(width);
    std::vector<glm::vec3> sky(w * static_cast<std::size_t>(height), glm::vec3(0.0f));
    // The direction each pixel's centre looks along (the inverse of sky.frag's EQUIRECT mapping).
    const auto direction = [&](int x, int y) {
        const float lon =
            ((static_cast<float>(x) + 0.5f) / static_cast<float>(width) - 0.5f) * 2.0f * pi;
        const float lat = (static_cast<float>(y) + 0.5f) / static_cast<float>(height) * pi;
        return glm::vec3(std::sin(lat) * std::sin(lon), std::cos(lat),
                         -std::sin(lat) * std::cos(lon));
    };
    // The band: brightest along the great circle whose pole is `band_pole`, mottled by noise.
    const glm::vec3 band_pole = glm::normalize(glm::vec3(0.35f, 0.8f, 0.45f));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const glm::vec3 d = direction(x, y);
            const float off_band = std::abs(glm::dot(d, band_pole));
            const float band = std::exp(-off_band * off_band / 0.02f);
            const float cloud = fbm(d * 4.0f, 5, seed + 17u);
            const float glow = band * (0.25f + 0.75f * cloud * cloud) * 0.11f;
            sky[static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)] =
                glow * glm::vec3(0.75f, 0.8f, 1.0f);
        }
    }
    // Stars: uniform on the sphere (z uniform in [-1, 1], longitude uniform), from hashes.
    for (int i = 0; i < stars; ++i) {
        const float u1 = lattice(i, 1, 0, seed);
        const float u2 = lattice(i, 2, 0, seed);
        const float u3 = lattice(i, 3, 0, seed);
        const float u4 = lattice(i, 4, 0, seed);
        const float cos_lat = 1.0f - 2.0f * u1; // the y of the direction
        const float lat = std::acos(cos_lat);
        const float lon = (u2 - 0.5f) * 2.0f * pi;
        const int x = std::clamp(
            static_cast<int>((lon / (2.0f * pi) + 0.5f) * static_cast<float>(width)), 0, width - 1);
        const int y =
            std::clamp(static_cast<int>(lat / pi * static_cast<float>(height)), 0, height - 1);
        // Few bright stars, many faint ones: brightness u^6.
        const float brightness = 0.15f + 0.85f * std::pow(u3, 6.0f);
        const glm::vec3 tint = u4 < 0.1f   ? glm::vec3(0.75f, 0.85f, 1.0f)
                               : u4 > 0.9f ? glm::vec3(1.0f, 0.85f, 0.65f)
                                           : glm::vec3(1.0f);
        glm::vec3& p = sky[static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)];
        p = glm::min(p + brightness * tint, glm::vec3(1.0f));
        if (brightness > 0.6f) { // the brightest get a cross of dimmer neighbours
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int nx = (x + dx + width) % width;
                const int ny = std::clamp(y + dy, 0, height - 1);
                glm::vec3& n = sky[static_cast<std::size_t>(ny) * w + static_cast<std::size_t>(nx)];
                n = glm::min(n + 0.35f * brightness * tint, glm::vec3(1.0f));
            }
        }
    }
    render::Image image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const glm::vec3 c = sky[static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)];
            image.set(x, y,
                      {static_cast<std::uint8_t>(std::lround(c.r * 255.0f)),
                       static_cast<std::uint8_t>(std::lround(c.g * 255.0f)),
                       static_cast<std::uint8_t>(std::lround(c.b * 255.0f)), 255});
        }
    }
    return image;
}

render::Image resample(const render::Image& source, int width, int height) {
    if (source.width < 1 || source.height < 1 || width < 1 || height < 1) {
        throw PreconditionError("demo::resample(): expected non-empty images");
    }
    render::Image out(width, height);
    const float sx = static_cast<float>(source.width) / static_cast<float>(width);
    const float sy = static_cast<float>(source.height) / static_cast<float>(height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            glm::vec3 sum(0.0f);
            float count = 0.0f;
            // The source footprint of this pixel, at least one source pixel wide; sampled at the
            // centres of the source pixels it covers, bilinearly when it is less than one wide.
            const int nx = std::max(1, static_cast<int>(std::ceil(sx)));
            const int ny = std::max(1, static_cast<int>(std::ceil(sy)));
            for (int j = 0; j < ny; ++j) {
                for (int i = 0; i < nx; ++i) {
                    const float fx = (static_cast<float>(x) +
                                      (static_cast<float>(i) + 0.5f) / static_cast<float>(nx)) *
                                         sx -
                                     0.5f;
                    const float fy = (static_cast<float>(y) +
                                      (static_cast<float>(j) + 0.5f) / static_cast<float>(ny)) *
                                         sy -
                                     0.5f;
                    const int x0 = static_cast<int>(std::floor(fx));
                    const int y0 = static_cast<int>(std::floor(fy));
                    const float tx = fx - static_cast<float>(x0);
                    const float ty = fy - static_cast<float>(y0);
                    auto texel = [&](int px, int py) {
                        px = ((px % source.width) + source.width) % source.width;
                        py = std::clamp(py, 0, source.height - 1);
                        const auto p = source.at(px, py);
                        return glm::vec3(p.r, p.g, p.b);
                    };
                    sum += glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), tx),
                                    glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), tx), ty);
                    count += 1.0f;
                }
            }
            const glm::vec3 c = sum / count + 0.5f;
            out.set(x, y,
                    {static_cast<std::uint8_t>(c.r), static_cast<std::uint8_t>(c.g),
                     static_cast<std::uint8_t>(c.b), 255});
        }
    }
    return out;
}

} // namespace orrery::demo
