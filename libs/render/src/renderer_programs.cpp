// Renderer's shader programs: each kind compiled at its first use, the lit mesh program once per
// combination of features and light counts.

#include "renderer_impl.hpp"

#include <string>
#include <vector>

#include <fmt/format.h>

#include <orrery/render/shader.hpp>

namespace orrery::render {

using namespace detail; // renderer_impl.hpp's shared types and constants

namespace {

std::string define_max_lights() {
    return fmt::format("MAX_LIGHTS {}", max_lights_per_kind);
}

} // namespace

Result<const Program*> Renderer::Impl::use_with_camera(ProgramKind kind, const Camera& camera) {
    const Result<const Program*> compiled = program(kind);
    if (compiled) {
        const Program& p = **compiled;
        p.use();
        p.set("u_View", camera.view);
        p.set("u_Projection", camera.projection);
    }
    return compiled;
}

Result<const Program*> Renderer::Impl::program(ProgramKind kind) {
    const int index = static_cast<int>(kind);
    const bool lit_variant = index < static_cast<int>(ProgramKind::LitExplode);
    // Light counts are at most max_lights_per_kind (16): 5 bits each above the 3 feature bits.
    const auto key = static_cast<std::uint32_t>(index | light_counts.x << 3 | light_counts.y << 8 |
                                                light_counts.z << 13);
    if (lit_variant) {
        if (const auto found = lit_programs.find(key); found != lit_programs.end()) {
            return &found->second;
        }
    } else if (Program& slot = programs[index]; slot) {
        return &slot;
    }
    struct Variant {
        std::vector<std::string_view> files;
        std::vector<std::string> defines;
        std::string_view label;
    };
    const std::string max_lights = define_max_lights();
    const Variant variants[] = {
        {{"mesh.vert", "mesh.geom", "mesh.frag", "shadows.frag"},
         {max_lights, "SHADOWS", "EMISSIVE_TEXTURES"},
         "mesh (lit, explode)"},
        {{"mesh.vert", "mesh.frag"}, {"UNLIT"}, "mesh (unlit)"},
        {{"mesh.vert", "mesh.geom", "mesh.frag"}, {"UNLIT"}, "mesh (unlit, explode)"},
        {{"normals.vert", "normals.geom", "color.frag"}, {}, "normals"},
        {{"lines.vert", "lines.frag"}, {}, "lines"},
        {{"course.vert", "course.frag"}, {max_lights}, "mesh (course look)"},
        {{"course.vert", "course.geom", "course.frag"},
         {max_lights},
         "mesh (course look, explode)"},
    };
    Variant lit;
    std::string lit_label; // lit.label's text
    if (lit_variant) {
        lit.files = {"mesh.vert", "mesh.frag"};
        lit.defines = {max_lights, fmt::format("POINT_LIGHTS {}", light_counts.x),
                       fmt::format("DIRECTIONAL_LIGHTS {}", light_counts.y),
                       fmt::format("SPOT_LIGHTS {}", light_counts.z)};
        std::string features;
        const auto feature = [&](int bit, const char* define, const char* name) {
            if ((index & bit) != 0) {
                lit.defines.emplace_back(define);
                features += fmt::format(", {}", name);
            }
        };
        feature(lit_shadows, "SHADOWS", "shadows");
        feature(lit_impostor, "IMPOSTOR", "impostors");
        feature(lit_emissive_textures, "EMISSIVE_TEXTURES", "emissive textures");
        if ((index & lit_shadows) != 0) {
            lit.files.emplace_back("shadows.frag");
        }
        if ((index & lit_impostor) != 0) {
            lit.files.emplace_back("impostor.vert");
        }
        lit_label = fmt::format("mesh (lit{}; {}, {}, {} lights)", features, light_counts.x,
                                light_counts.y, light_counts.z);
        lit.label = lit_label;
    }
    const Variant& variant =
        lit_variant ? lit : variants[index - static_cast<int>(ProgramKind::LitExplode)];
    Result<Program> compiled =
        Program::compile(render_shaders(), variant.files, variant.defines, variant.label);
    if (!compiled) {
        return compiled.error();
    }
    if (lit_variant) {
        return &lit_programs.emplace(key, std::move(compiled).value()).first->second;
    }
    programs[index] = std::move(compiled).value();
    return &programs[index];
}

} // namespace orrery::render
