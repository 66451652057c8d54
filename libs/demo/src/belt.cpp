#include <orrery/demo/belt.hpp>

#include <cmath>
#include <cstdio>
#include <regex>

#include <glm/glm.hpp>

namespace orrery::demo {

namespace {

// splitmix64: a tiny generator whose output is fixed by its definition, unlike the standard
// library's distributions, so the generated scene is identical on every platform.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    /// Uniform in [0, 1).
    float next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        return static_cast<float>(z >> 40) / static_cast<float>(1ull << 24);
    }
    float range(float lo, float hi) { return lo + (hi - lo) * next(); }

private:
    std::uint64_t state_;
};

std::string format(const char* pattern, auto... values) {
    char buffer[512];
    const int n = std::snprintf(buffer, sizeof buffer, pattern, values...);
    return std::string(buffer, static_cast<std::size_t>(std::max(0, std::min(n, 511))));
}

} // namespace

std::string asteroid_belt_xml(const BeltOptions& o, int indent) {
    if (o.rocks < 1 || !(o.inner_radius > 0.0f) || !(o.outer_radius > o.inner_radius) ||
        !(o.thickness >= 0.0f) || indent < 0) {
        throw PreconditionError(format(
            "demo::asteroid_belt_xml(): expected rocks >= 1, 0 < inner < outer, thickness >= 0, "
            "indent >= 0, got %d, %g, %g, %g, %d",
            o.rocks, static_cast<double>(o.inner_radius), static_cast<double>(o.outer_radius),
            static_cast<double>(o.thickness), indent));
    }
    Random random(o.seed);
    const std::string pad(static_cast<std::size_t>(indent), ' ');
    std::string out;
    out.reserve(static_cast<std::size_t>(o.rocks) * 400);
    for (int i = 0; i < o.rocks; ++i) {
        // Uniform over the annulus's area, so the belt is not denser at its inner edge.
        const float r = std::sqrt(
            random.range(o.inner_radius * o.inner_radius, o.outer_radius * o.outer_radius));
        const float angle = random.range(0.0f, 6.2831853f);
        // A triangular distribution across the belt's plane: thin at the top and bottom.
        const float y = o.thickness * (random.next() + random.next() - 1.0f);
        const glm::vec3 axis = glm::normalize(glm::vec3(
            random.range(-1.0f, 1.0f), random.range(0.2f, 1.0f), random.range(-1.0f, 1.0f)));
        const float period = random.range(6.0f, 40.0f);
        const float size = 0.06f * std::pow(4.0f, random.next()); // 0.06 .. 0.24, mostly small
        const glm::vec3 scale = size * glm::vec3(random.range(0.6f, 1.0f), random.range(0.5f, 0.9f),
                                                 random.range(0.6f, 1.0f));
        const float tint = random.range(0.75f, 1.0f);
        const int diffuse_r = static_cast<int>(170.0f * tint);
        const int diffuse_g = static_cast<int>(155.0f * tint);
        const int diffuse_b = static_cast<int>(135.0f * tint);
        out += pad;
        out += format("<group><transform><translate x=\"%.3f\" y=\"%.3f\" z=\"%.3f\"/>"
                      "<rotate time=\"%.2f\" x=\"%.3f\" y=\"%.3f\" z=\"%.3f\"/>"
                      "<scale x=\"%.3f\" y=\"%.3f\" z=\"%.3f\"/></transform>",
                      static_cast<double>(r * std::cos(angle)), static_cast<double>(y),
                      static_cast<double>(r * std::sin(angle)), static_cast<double>(period),
                      static_cast<double>(axis.x), static_cast<double>(axis.y),
                      static_cast<double>(axis.z), static_cast<double>(scale.x),
                      static_cast<double>(scale.y), static_cast<double>(scale.z));
        out += format("<models><model file=\"%s\"><texture file=\"%s\"/><color>"
                      "<diffuse R=\"%d\" G=\"%d\" B=\"%d\"/><ambient R=\"40\" G=\"36\" B=\"32\"/>"
                      "<specular R=\"20\" G=\"20\" B=\"20\"/><emissive R=\"0\" G=\"0\" B=\"0\"/>"
                      "<shininess value=\"8\"/></color></model></models></group>\n",
                      o.model.c_str(), o.texture.c_str(), diffuse_r, diffuse_g, diffuse_b);
    }
    return out;
}

Result<std::string> expand_template(std::string_view template_text, std::string_view template_name,
                                    const BeltOptions& belt, std::string_view texture_suffix) {
    // Rename the template's textures first: the regex then runs over a few kilobytes, not the
    // belt's megabytes, and the belt's own texture gets the suffix directly.
    std::string text(template_text);
    BeltOptions renamed = belt;
    if (!texture_suffix.empty()) {
        static const std::regex texture(R"((<(?:texture|skybox)\s+file\s*=\s*")([^"]+)\.png")");
        text = std::regex_replace(text, texture, "$1$2" + std::string(texture_suffix) + ".png\"");
        const auto dot = renamed.texture.rfind(".png");
        if (dot != std::string::npos) {
            renamed.texture.insert(dot, texture_suffix);
        }
    }
    const auto at = text.find(belt_marker);
    if (at == std::string::npos) {
        return Error{std::string(template_name), 0,
                     "the asteroid-belt marker " + std::string(belt_marker) + " is missing"};
    }
    if (text.find(belt_marker, at + 1) != std::string::npos) {
        return Error{std::string(template_name), 0,
                     "the asteroid-belt marker " + std::string(belt_marker) + " appears twice"};
    }
    const auto line_start = text.rfind('\n', at);
    const std::size_t column = line_start == std::string::npos ? at : at - line_start - 1;
    std::string out;
    out.reserve(text.size() + static_cast<std::size_t>(belt.rocks) * 400);
    out.append(text, 0, at - column);
    out += asteroid_belt_xml(renamed, static_cast<int>(column));
    std::size_t rest = at + belt_marker.size();
    if (rest < text.size() && text[rest] == '\r') {
        ++rest;
    }
    if (rest < text.size() && text[rest] == '\n') {
        ++rest;
    }
    out.append(text, rest);
    return out;
}

} // namespace orrery::demo
