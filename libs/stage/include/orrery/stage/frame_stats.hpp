#pragma once
// Per-frame statistics of a rendered sequence (`engine --headless --stats FILE.json`): GPU time
// per pass (render::PassTimer), draw calls, objects and triangles drawn and culled.

#include <filesystem>
#include <span>
#include <string_view>

#include <orrery/geometry/result.hpp>
#include <orrery/render/pass_timer.hpp>
#include <orrery/render/renderer.hpp>

namespace orrery::stage {

struct FrameStats {
    long long index = 0; ///< the frame's number in the animation
    double time = 0.0;   ///< scene time, seconds
    render::PassTimes passes;
    render::RenderStats render;
};

/// Writes `frames` as JSON to `path`, atomically (whole or not at all):
///   {"format": "orrery-stats", "version": 1, "scene": SCENE, "width": W, "height": H,
///    "frames": [{"index": 0, "time": 0.0, "passMs": {"scene": 1.5, "bright": ..., "bloom": ...,
///                "composite": ...}, "drawCalls": 12, "objects": 5038, "objectsCulled": 40,
///                "triangles": 81234, "trianglesCulled": 1920, "lodObjects": 4000,
///                "lodTrianglesSaved": 56000, "shadowMaps": 6,
///                "shadowMapsReused": 0, "shadowMapsEmpty": 2, "shadowTexelsCleared": 720000,
///                "shadowDrawCalls": 14,
///                "shadowTriangles": 52000}, ...]}
/// Times are GPU milliseconds; a pass the frame did not run is left out of passMs.
[[nodiscard]] Status write_frame_stats(const std::filesystem::path& path, std::string_view scene,
                                       int width, int height, std::span<const FrameStats> frames);

} // namespace orrery::stage
