// Renderer's shader programs: each kind compiled at its first use, the programs that light (the
// lit mesh program per combination of features, its explode view, the course look's two) once per
// combination of light counts.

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
    // The programs that light: the frame's light counts are compiled into them (counted_programs).
    const bool counted = lit_variant || kind == ProgramKind::LitExplode ||
                         kind == ProgramKind::Course || kind == ProgramKind::CourseExplode;
    // Light counts are at most max_lights_per_kind (16): 5 bits each above the 4 kind bits.
    static_assert(static_cast<int>(ProgramKind::Count) <= 16 && max_lights_per_kind < 32);
    const auto key = static_cast<std::uint32_t>(index | light_counts.x << 4 | light_counts.y << 9 |
                                                light_counts.z << 14);
    if (counted) {
        if (const auto found = counted_programs.find(key); found != counted_programs.end()) {
            return &found->second;
        }
    } else if (Program& slot = programs[index]; slot) {
        return &slot;
    }
    struct Variant {
        std::vector<std::string_view> files;
        std::vector<std::string> defines;
        std::string label;
    };
    const std::string max_lights = define_max_lights();
    const Variant variants[] = {
        {{"mesh.vert", "mesh.geom", "mesh.frag", "shadows.frag"},
         {max_lights, "SHADOWS", "EMISSIVE_TEXTURES"},
         "mesh (lit, explode"},
        {{"mesh.vert", "mesh.frag"}, {"UNLIT"}, "mesh (unlit)"},
        {{"mesh.vert", "mesh.geom", "mesh.frag"}, {"UNLIT"}, "mesh (unlit, explode)"},
        {{"normals.vert", "normals.geom", "color.frag"}, {}, "normals"},
        {{"lines.vert", "lines.frag"}, {}, "lines"},
        {{"course.vert", "course.frag"}, {max_lights}, "mesh (course look"},
        {{"course.vert", "course.geom", "course.frag"}, {max_lights}, "mesh (course look, explode"},
    };
    Variant variant;
    if (lit_variant) {
        variant.files = {"mesh.vert", "mesh.frag"};
        variant.defines = {max_lights};
        variant.label = "mesh (lit";
        const auto feature = [&](int bit, const char* define, const char* name) {
            if ((index & bit) != 0) {
                variant.defines.emplace_back(define);
                variant.label += fmt::format(", {}", name);
            }
        };
        feature(lit_shadows, "SHADOWS", "shadows");
        feature(lit_impostor, "IMPOSTOR", "impostors");
        feature(lit_emissive_textures, "EMISSIVE_TEXTURES", "emissive textures");
        if ((index & lit_shadows) != 0) {
            variant.files.emplace_back("shadows.frag");
        }
        if ((index & lit_impostor) != 0) {
            variant.files.emplace_back("impostor.vert");
        }
    } else {
        variant = variants[index - static_cast<int>(ProgramKind::LitExplode)];
    }
    if (counted) {
        variant.defines.insert(variant.defines.end(),
                               {fmt::format("POINT_LIGHTS {}", light_counts.x),
                                fmt::format("DIRECTIONAL_LIGHTS {}", light_counts.y),
                                fmt::format("SPOT_LIGHTS {}", light_counts.z)});
        variant.label +=
            fmt::format("; {}, {}, {} lights)", light_counts.x, light_counts.y, light_counts.z);
    }
    Result<Program> compiled =
        Program::compile(render_shaders(), variant.files, variant.defines, variant.label);
    if (!compiled) {
        return compiled.error();
    }
    if (counted) {
        return &counted_programs.emplace(key, std::move(compiled).value()).first->second;
    }
    programs[index] = std::move(compiled).value();
    return &programs[index];
}

} // namespace orrery::render
