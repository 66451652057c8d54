#include "polygon.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

namespace orrery::geometry::detail {

namespace {

// Twice the signed area of (a, b, c): > 0 when they turn counter-clockwise.
double turn(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Whether p lies in the counter-clockwise triangle (a, b, c), its edges included.
bool inside(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& p) {
    return turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0;
}

void fan(std::uint32_t first, const std::vector<std::uint32_t>& next, std::size_t count,
         std::vector<std::uint32_t>& out) {
    std::uint32_t b = next[first];
    for (std::size_t k = 2; k < count; ++k) {
        const std::uint32_t c = next[b];
        out.insert(out.end(), {first, b, c});
        b = c;
    }
}

// Containment tests an ear clipping may spend before it finishes the polygon as a fan: a hostile
// file with a 100 000-corner concave face must not stall the reader.
constexpr std::uint64_t budget = 10'000'000;

} // namespace

Triangulation triangulate_polygon(const glm::vec3* points, std::size_t n,
                                  std::vector<std::uint32_t>& out) {
    const auto count = static_cast<std::uint32_t>(n);
    std::vector<std::uint32_t> next(n);
    std::vector<std::uint32_t> prev(n);
    for (std::uint32_t i = 0; i < count; ++i) {
        next[i] = i + 1 == count ? 0 : i + 1;
        prev[i] = i == 0 ? count - 1 : i - 1;
    }
    if (n == 3) {
        out.insert(out.end(), {0, 1, 2});
        return Triangulation::Exact;
    }
    // The Newell normal: robust for non-planar faces; its largest component picks the plane.
    glm::dvec3 normal(0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 a(points[i]);
        const glm::dvec3 b(points[next[i]]);
        normal.x += (a.y - b.y) * (a.z + b.z);
        normal.y += (a.z - b.z) * (a.x + b.x);
        normal.z += (a.x - b.x) * (a.y + b.y);
    }
    const glm::dvec3 size = glm::abs(normal);
    if (!(size.x + size.y + size.z > 0.0) || !std::isfinite(size.x + size.y + size.z)) {
        fan(0, next, n, out); // no area to triangulate
        return Triangulation::Fallback;
    }
    const int k = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
    // (y, z), (z, x) or (x, y): the projection's signed area has the sign of normal[k].
    int u = (k + 1) % 3;
    int v = (k + 2) % 3;
    if (normal[k] < 0) {
        std::swap(u, v);
    }
    std::vector<glm::dvec2> q(n);
    for (std::size_t i = 0; i < n; ++i) {
        q[i] = {static_cast<double>(points[i][u]), static_cast<double>(points[i][v])};
    }
    std::vector<char> reflex(n, 0);
    std::vector<std::uint32_t> reflex_list;
    const auto update = [&](std::uint32_t i) {
        reflex[i] = turn(q[prev[i]], q[i], q[next[i]]) <= 0 ? 1 : 0;
    };
    for (std::uint32_t i = 0; i < count; ++i) {
        update(i);
        if (reflex[i] != 0) {
            reflex_list.push_back(i);
        }
    }
    if (reflex_list.empty()) {
        fan(0, next, n, out); // convex: the fan is exact and keeps the file's diagonals
        return Triangulation::Exact;
    }
    // Ear clipping. Only reflex (or flat) corners can lie inside a candidate ear, and a corner
    // only ever turns from reflex to convex as ears are cut, so the list is tested, never grown.
    std::vector<char> alive(n, 1);
    Triangulation result = Triangulation::Exact;
    std::uint64_t spent = 0;
    std::size_t remaining = n;
    std::uint32_t i = 0;
    std::size_t misses = 0;
    const auto cut = [&](std::uint32_t e) {
        const std::uint32_t a = prev[e];
        const std::uint32_t c = next[e];
        out.insert(out.end(), {a, e, c});
        next[a] = c;
        prev[c] = a;
        alive[e] = 0;
        --remaining;
        update(a);
        update(c);
    };
    while (remaining > 3) {
        if (spent > budget) {
            fan(i, next, remaining, out);
            return Triangulation::Fallback;
        }
        const std::uint32_t a = prev[i];
        const std::uint32_t c = next[i];
        bool ear = reflex[i] == 0;
        for (std::size_t r = 0; ear && r < reflex_list.size(); ++r) {
            const std::uint32_t p = reflex_list[r];
            ++spent;
            if (alive[p] == 0 || reflex[p] == 0 || p == a || p == i || p == c) {
                continue;
            }
            // A corner repeated at an ear's corner (a polygon with a bridged hole) is not inside.
            if (q[p] == q[a] || q[p] == q[i] || q[p] == q[c]) {
                continue;
            }
            ear = !inside(q[a], q[i], q[c], q[p]);
        }
        if (ear) {
            cut(i);
            i = a;
            misses = 0;
            continue;
        }
        i = c;
        if (++misses > remaining) {
            // No ear anywhere: the polygon crosses itself or folds onto a line. Cut the corner
            // that turns most to the left (the least wrong triangle) and go on.
            std::uint32_t best = i;
            double most = -INFINITY;
            std::uint32_t j = i;
            spent += remaining;
            for (std::size_t s = 0; s < remaining; ++s, j = next[j]) {
                const double t = turn(q[prev[j]], q[j], q[next[j]]);
                if (t > most) {
                    most = t;
                    best = j;
                }
            }
            i = prev[best];
            cut(best);
            misses = 0;
            result = Triangulation::Fallback;
        }
    }
    out.insert(out.end(), {prev[i], i, next[i]});
    return result;
}

} // namespace orrery::geometry::detail
