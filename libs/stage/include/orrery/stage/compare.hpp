#pragma once
// Comparing a rendered picture with a reference picture the way docs/CONFORMANCE.md measures it:
// the tolerant F-score of the two foreground masks, its precision and recall, and the mean colour
// difference over the reference's foreground. The conformance tests and `orrery-compare` both use
// these functions, so the metric lives in one place.
//
//   foreground: a pixel whose largest channel exceeds `threshold` (the references' background is
//               black);
//   precision P = our foreground pixels with a reference foreground pixel within `tolerance`
//                 (a square of side 2 tolerance + 1) / our foreground pixels;
//   recall    R = reference foreground pixels with one of ours within `tolerance` / theirs;
//   F = 2 P R / (P + R) (0 when both are 0);
//   colour    = mean |ours - theirs| per RGB channel (0-255) over the reference's foreground.
//
// A reference may be a window capture (title bar and borders around the client area) or a
// hand-cropped one: `place` says where our picture's top-left pixel lies in it, and pixels of ours
// that fall outside the reference are left out of every count.

#include <optional>

#include <orrery/geometry/result.hpp>
#include <orrery/render/image.hpp>

namespace orrery::stage {

/// How far find_client_area() looks: a capture may be at most this many pixels wider or taller
/// than our picture (a title bar and borders), and is searched this far past each edge.
inline constexpr int max_capture_margin = 64;
inline constexpr int client_search_slack = 4;

struct CompareOptions {
    /// Radius in pixels, in [0, 64] (a 1-2 px offset between two rasterisers is no error).
    int tolerance = 2;
    int threshold = 40; ///< foreground: largest channel > threshold, in [0, 254]
};

/// Where our picture's pixel (0, 0) lies in the reference.
struct Placement {
    int x = 0;
    int y = 0;
    friend bool operator==(const Placement&, const Placement&) = default;
};

struct Comparison {
    double precision = 0.0;
    double recall = 0.0;
    double f = 0.0;
    double colour = 0.0;     ///< 0-255; 255 when the reference has no foreground here
    long long ours = 0;      ///< our foreground pixels counted
    long long theirs = 0;    ///< reference foreground pixels counted
    Placement placement;     ///< the placement measured
    int compared_width = 0;  ///< columns of ours that lie inside the reference
    int compared_height = 0; ///< rows of ours that lie inside the reference
};

/// Compares `ours` with `theirs` placed at `placement`. Preconditions (PreconditionError):
/// options in range, both images non-empty.
[[nodiscard]] Comparison compare_pictures(const render::Image& ours, const render::Image& theirs,
                                          Placement placement = {},
                                          const CompareOptions& options = {});

/// Finds where a picture the size of `ours` lies in the window capture `capture`: the placement
/// with the best F-score among x in [-slack, capture.width - ours.width + slack] and likewise y
/// (slack = client_search_slack), searched on a sparse sample first and then exactly around the
/// best candidates. A capture of ours' size gives (0, 0) without search. An Error (no file, line
/// 0) when the capture is more than max_capture_margin pixels larger than ours in either
/// direction, or smaller by more than the slack.
[[nodiscard]] Result<Placement> find_client_area(const render::Image& ours,
                                                 const render::Image& capture,
                                                 const CompareOptions& options = {});

/// The part of `theirs` under our picture at `placement`, of ours' size; black (alpha 255) where
/// the reference has no pixel.
[[nodiscard]] render::Image client_area(const render::Image& theirs, Placement placement, int width,
                                        int height);

/// `ours | theirs' client area | |ours - theirs| x 4` side by side, all of ours' size. The
/// difference panel is per channel, amplified four times and clamped to 255.
[[nodiscard]] render::Image difference_picture(const render::Image& ours,
                                               const render::Image& theirs,
                                               Placement placement = {});

} // namespace orrery::stage
