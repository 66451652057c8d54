#include <orrery/stage/frame_stats.hpp>

#include <cmath>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "atomic_file.hpp"

namespace orrery::stage {

namespace {

void append_json_string(std::string& out, std::string_view text) {
    out += '"';
    for (const char c : text) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<unsigned>(c));
            } else {
                out += c;
            }
        }
    }
    out += '"';
}

} // namespace

Status write_frame_stats(const std::filesystem::path& path, std::string_view scene, int width,
                         int height, std::span<const FrameStats> frames) {
    std::string out = R"({"format": "orrery-stats", "version": 1, "scene": )";
    append_json_string(out, scene);
    fmt::format_to(std::back_inserter(out), ", \"width\": {}, \"height\": {}, \"frames\": [", width,
                   height);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const FrameStats& f = frames[i];
        fmt::format_to(std::back_inserter(out),
                       "{}\n  {{\"index\": {}, \"time\": {}, \"passMs\": {{", i == 0 ? "" : ",",
                       f.index, f.time);
        bool first = true;
        for (std::size_t p = 0; p < render::pass_count; ++p) {
            const double ms = f.passes.ms[p];
            if (ms < 0.0 || !std::isfinite(ms)) {
                continue;
            }
            fmt::format_to(std::back_inserter(out), "{}\"{}\": {:.4f}", first ? "" : ", ",
                           render::to_string(static_cast<render::Pass>(p)), ms);
            first = false;
        }
        const render::RenderStats& r = f.render;
        fmt::format_to(
            std::back_inserter(out),
            "}}, \"drawCalls\": {}, \"objects\": {}, \"objectsCulled\": {}, "
            "\"triangles\": {}, \"trianglesCulled\": {}, \"lodObjects\": {}, "
            "\"lodTrianglesSaved\": {}, \"impostors\": {}, \"shadowMaps\": {}, "
            "\"shadowMapsReused\": {}, \"shadowMapsEmpty\": {}, \"shadowTexelsCleared\": {}, "
            "\"shadowDrawCalls\": {}, "
            "\"shadowTriangles\": {}}}",
            r.mesh_draw_calls, r.objects, r.objects_culled, r.triangles, r.triangles_culled,
            r.lod_objects, r.lod_triangles_saved, r.impostors, r.shadow_maps, r.shadow_maps_reused,
            r.shadow_maps_empty, r.shadow_texels_cleared, r.shadow_draw_calls, r.shadow_triangles);
    }
    out += "\n]}\n";
    return write_file_atomically(path, std::as_bytes(std::span(out)));
}

} // namespace orrery::stage
