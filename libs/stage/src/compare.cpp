#include <orrery/stage/compare.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

namespace orrery::stage {

namespace {

using render::Image;

struct Mask {
    int width = 0, height = 0;
    std::vector<std::uint8_t> bits;
    [[nodiscard]] bool at(int x, int y) const {
        return bits[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)] != 0;
    }
};

Mask foreground(const Image& image, int threshold) {
    Mask mask{image.width, image.height,
              std::vector<std::uint8_t>(static_cast<std::size_t>(image.width) *
                                        static_cast<std::size_t>(image.height))};
    for (std::size_t i = 0; i < mask.bits.size(); ++i) {
        const std::uint8_t* p = &image.rgba[i * 4];
        mask.bits[i] = std::max({p[0], p[1], p[2]}) > threshold ? 1 : 0;
    }
    return mask;
}

// Square dilation by `radius`, separable (rows, then columns), with a running count so the cost
// does not grow with the radius.
Mask dilate(const Mask& in, int radius) {
    if (radius == 0) {
        return in;
    }
    const int w = in.width, h = in.height;
    const auto index = [w](int x, int y) {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
               static_cast<std::size_t>(x);
    };
    Mask rows = in;
    for (int y = 0; y < h; ++y) {
        int count = 0;
        for (int x = 0; x < std::min(radius, w); ++x) {
            count += in.bits[index(x, y)];
        }
        for (int x = 0; x < w; ++x) {
            if (x + radius < w) {
                count += in.bits[index(x + radius, y)];
            }
            if (x - radius - 1 >= 0) {
                count -= in.bits[index(x - radius - 1, y)];
            }
            rows.bits[index(x, y)] = count > 0 ? 1 : 0;
        }
    }
    Mask out = rows;
    for (int x = 0; x < w; ++x) {
        int count = 0;
        for (int y = 0; y < std::min(radius, h); ++y) {
            count += rows.bits[index(x, y)];
        }
        for (int y = 0; y < h; ++y) {
            if (y + radius < h) {
                count += rows.bits[index(x, y + radius)];
            }
            if (y - radius - 1 >= 0) {
                count -= rows.bits[index(x, y - radius - 1)];
            }
            out.bits[index(x, y)] = count > 0 ? 1 : 0;
        }
    }
    return out;
}

// The masks of one comparison, made once and measured at many placements.
struct Prepared {
    const Image* ours = nullptr;
    const Image* theirs = nullptr;
    Mask our_mask, our_dilated, their_mask, their_dilated;
};

Prepared prepare(const Image& ours, const Image& theirs, const CompareOptions& options) {
    Prepared p{&ours,
               &theirs,
               foreground(ours, options.threshold),
               {},
               foreground(theirs, options.threshold),
               {}};
    p.our_dilated = dilate(p.our_mask, options.tolerance);
    p.their_dilated = dilate(p.their_mask, options.tolerance);
    return p;
}

// Every `step`-th row and column (step 1: every pixel).
Comparison measure(const Prepared& p, Placement at, int step, bool colour) {
    const Image& ours = *p.ours;
    const Image& theirs = *p.theirs;
    const int x0 = std::max(0, -at.x), x1 = std::min(ours.width, theirs.width - at.x);
    const int y0 = std::max(0, -at.y), y1 = std::min(ours.height, theirs.height - at.y);
    long long ours_n = 0, ours_hit = 0, theirs_n = 0, theirs_hit = 0, colour_sum = 0;
    for (int y = y0; y < y1; y += step) {
        for (int x = x0; x < x1; x += step) {
            const int tx = x + at.x, ty = y + at.y;
            if (p.our_mask.at(x, y)) {
                ++ours_n;
                ours_hit += p.their_dilated.at(tx, ty) ? 1 : 0;
            }
            if (p.their_mask.at(tx, ty)) {
                ++theirs_n;
                theirs_hit += p.our_dilated.at(x, y) ? 1 : 0;
                if (colour) {
                    const Image::Pixel a = ours.at(x, y);
                    const Image::Pixel b = theirs.at(tx, ty);
                    colour_sum += std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
                }
            }
        }
    }
    Comparison c;
    c.precision = ours_n ? double(ours_hit) / double(ours_n) : 0.0;
    c.recall = theirs_n ? double(theirs_hit) / double(theirs_n) : 0.0;
    c.f = c.precision + c.recall > 0 ? 2 * c.precision * c.recall / (c.precision + c.recall) : 0.0;
    c.colour = theirs_n ? double(colour_sum) / double(theirs_n * 3) : 255.0;
    c.ours = ours_n;
    c.theirs = theirs_n;
    c.placement = at;
    c.compared_width = std::max(0, x1 - x0);
    c.compared_height = std::max(0, y1 - y0);
    return c;
}

void check(const Image& ours, const Image& theirs, const CompareOptions& options,
           const char* function) {
    if (options.tolerance < 0 || options.tolerance > 64 || options.threshold < 0 ||
        options.threshold > 254) {
        throw PreconditionError(fmt::format("stage::{}(): expected tolerance in [0, 64] and "
                                            "threshold in [0, 254], got {} and {}",
                                            function, options.tolerance, options.threshold));
    }
    if (ours.width < 1 || ours.height < 1 || theirs.width < 1 || theirs.height < 1) {
        throw PreconditionError(fmt::format("stage::{}(): expected non-empty images, got {}x{} "
                                            "and {}x{}",
                                            function, ours.width, ours.height, theirs.width,
                                            theirs.height));
    }
}

} // namespace

Comparison compare_pictures(const Image& ours, const Image& theirs, Placement placement,
                            const CompareOptions& options) {
    check(ours, theirs, options, "compare_pictures");
    return measure(prepare(ours, theirs, options), placement, 1, true);
}

Result<Placement> find_client_area(const Image& ours, const Image& capture,
                                   const CompareOptions& options) {
    check(ours, capture, options, "find_client_area");
    const int dw = capture.width - ours.width, dh = capture.height - ours.height;
    if (dw == 0 && dh == 0) {
        return Placement{};
    }
    if (dw > max_capture_margin || dh > max_capture_margin || dw < -client_search_slack ||
        dh < -client_search_slack) {
        return Error{"", 0,
                     fmt::format("the capture is {}x{} and the picture {}x{}: a window capture "
                                 "may be at most {} px larger (title bar and borders) and {} px "
                                 "smaller; crop it to the window",
                                 capture.width, capture.height, ours.width, ours.height,
                                 max_capture_margin, client_search_slack)};
    }
    const Prepared p = prepare(ours, capture, options);
    const int s = client_search_slack;
    // A sparse pass over every placement (every 3rd row and column), then the exact measure at
    // the best few and their neighbours: a wrong placement puts the title bar or the borders
    // over the picture, which costs F far more than the sampling error.
    struct Candidate {
        double f;
        Placement at;
    };
    std::vector<Candidate> candidates;
    for (int y = std::min(0, dh) - s; y <= std::max(0, dh) + s; ++y) {
        for (int x = std::min(0, dw) - s; x <= std::max(0, dw) + s; ++x) {
            candidates.push_back({measure(p, {x, y}, 3, false).f, {x, y}});
        }
    }
    const std::size_t keep = std::min<std::size_t>(4, candidates.size());
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep),
                      candidates.end(), [](const Candidate& a, const Candidate& b) {
                          return a.f > b.f ||
                                 (a.f == b.f &&
                                  (a.at.y < b.at.y || (a.at.y == b.at.y && a.at.x < b.at.x)));
                      });
    Candidate best{-1.0, {}};
    for (std::size_t i = 0; i < keep; ++i) {
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const Placement at{candidates[i].at.x + dx, candidates[i].at.y + dy};
                const double f = measure(p, at, 1, false).f;
                if (f > best.f) {
                    best = {f, at};
                }
            }
        }
    }
    return best.at;
}

Image client_area(const Image& theirs, Placement placement, int width, int height) {
    Image out(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const int tx = x + placement.x, ty = y + placement.y;
            const bool inside = tx >= 0 && ty >= 0 && tx < theirs.width && ty < theirs.height;
            out.set(x, y, inside ? theirs.at(tx, ty) : Image::Pixel{0, 0, 0, 255});
        }
    }
    return out;
}

Image difference_picture(const Image& ours, const Image& theirs, Placement placement) {
    const Image client = client_area(theirs, placement, ours.width, ours.height);
    Image out(ours.width * 3, ours.height);
    for (int y = 0; y < ours.height; ++y) {
        for (int x = 0; x < ours.width; ++x) {
            const Image::Pixel a = ours.at(x, y);
            const Image::Pixel b = client.at(x, y);
            const auto amplified = [](int u, int v) {
                return static_cast<std::uint8_t>(std::min(255, std::abs(u - v) * 4));
            };
            out.set(x, y, {a.r, a.g, a.b, 255});
            out.set(ours.width + x, y, {b.r, b.g, b.b, 255});
            out.set(2 * ours.width + x, y,
                    {amplified(a.r, b.r), amplified(a.g, b.g), amplified(a.b, b.b), 255});
        }
    }
    return out;
}

} // namespace orrery::stage
