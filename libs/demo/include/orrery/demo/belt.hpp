#pragma once
// The demo scene's generated part: an asteroid belt of many small groups that all draw one rock
// mesh (so the renderer instances them), spliced into the hand-written solar-system template.

#include <cstdint>
#include <string>
#include <string_view>

#include <orrery/geometry/result.hpp>

namespace orrery::demo {

struct BeltOptions {
    int rocks = 5000;           ///< number of asteroid groups, >= 1
    float inner_radius = 24.5f; ///< scene units, > 0
    float outer_radius = 29.0f; ///< > inner_radius
    float thickness = 0.8f;     ///< largest |y| of a rock's centre
    std::uint32_t seed = 2024;  ///< the same seed gives the same belt, byte for byte
    std::string model = "asteroid.3d";
    std::string texture = "asteroid.png";
};

/// The belt as XML: one `<group>` per rock, each a line indented by `indent` spaces, with a static
/// translate, a timed rotate (tumbling) and a non-uniform scale, drawing `options.model`.
/// Precondition: the options' documented ranges.
[[nodiscard]] std::string asteroid_belt_xml(const BeltOptions& options, int indent);

/// The marker line in the template that asteroid_belt_xml() replaces.
inline constexpr std::string_view belt_marker = "<!-- @asteroid-belt@ -->";

/// Replaces the belt marker of `template_text` with `belt` (indented like the marker) and, when
/// `texture_suffix` is not empty, renames every `<texture file="NAME.png">` to NAME + suffix +
/// ".png". Fails, naming `template_name`, when the marker is missing or appears twice.
[[nodiscard]] Result<std::string> expand_template(std::string_view template_text,
                                                  std::string_view template_name,
                                                  const BeltOptions& belt,
                                                  std::string_view texture_suffix);

} // namespace orrery::demo
