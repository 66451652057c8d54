// Bicubic Bezier patches as surfaces: evaluation, normals, and tessellation into a mesh.
//
// Precision. evaluate_patch() and patch_normal() work in double. The tessellator works in float
// (4 floats per SIMD register instead of 2 doubles, and half the memory traffic), which is
// accurate wherever the surface is well-conditioned: per patch, in double, it takes the box, moves
// the control points to the box's centre (so float values are no larger than the patch) and
// evaluates the four row curves, reused by every grid row; per vertex, in float, it blends them
// into S, dS/du and dS/dv. A vertex whose float derivatives are too small for their rounding
// (see `keep_float`: the collapsed edges of the teapot's lid and bottom and nothing else there)
// gets its position, normal and tangent in double exactly as patch_normal() computes them,
// degenerate-edge fallback included. The test errs towards double, never the other way.
#include <orrery/geometry/bezier.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "detail.hpp"

namespace orrery::geometry {

namespace {

// Cubic Bernstein basis and its derivative at t.
void bernstein(double t, double b[4], double d[4]) {
    const double s = 1.0 - t;
    b[0] = s * s * s;
    b[1] = 3.0 * t * s * s;
    b[2] = 3.0 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3.0 * s * s;
    d[1] = 3.0 * s * s - 6.0 * t * s;
    d[2] = 6.0 * t * s - 3.0 * t * t;
    d[3] = 3.0 * t * t;
}

// The corners of the box around a patch's control points.
struct Box {
    glm::dvec3 lo;
    glm::dvec3 hi;
};

Box patch_box(const PatchSet& set, std::size_t patch) {
    Box box{glm::dvec3(set.points[set.patches[patch][0]]), glm::dvec3(0.0)};
    box.hi = box.lo;
    for (std::uint32_t k : set.patches[patch]) {
        box.lo = glm::min(box.lo, glm::dvec3(set.points[k]));
        box.hi = glm::max(box.hi, glm::dvec3(set.points[k]));
    }
    return box;
}

double patch_extent(const PatchSet& set, std::size_t patch) {
    const Box box = patch_box(set, patch);
    return glm::length(box.hi - box.lo);
}

// normalize(cross(du, dv)) when that is well-defined relative to the patch size.
bool unit_cross(const PatchSample& s, double tolerance, glm::dvec3& out) {
    const glm::dvec3 n = glm::cross(s.d_du, s.d_dv);
    const double len = glm::length(n);
    if (!(len > tolerance)) {
        return false;
    }
    out = n / len;
    return true;
}

constexpr double insets[] = {1e-4, 1e-3, 1e-2, 1e-1};

// The sample whose cross product gives the normal at (u, v): (u, v) itself, or the nearest inset.
PatchSample normal_sample(const PatchSet& set, std::size_t patch, double u, double v,
                          double tolerance, glm::dvec3& normal, bool& found) {
    PatchSample s = evaluate_patch(set, patch, u, v);
    found = unit_cross(s, tolerance, normal);
    for (std::size_t k = 0; !found && k < std::size(insets); ++k) {
        const double du = u + 2.0 * insets[k] * (0.5 - u);
        const double dv = v + 2.0 * insets[k] * (0.5 - v);
        PatchSample inset = evaluate_patch(set, patch, du, dv);
        if (unit_cross(inset, tolerance, normal)) {
            found = true;
            s.d_du = inset.d_du;
            s.d_dv = inset.d_dv;
        }
    }
    return s;
}

// The degenerate-normal tolerance of a patch: |dS/du x dS/dv| at or below it has no direction.
double normal_tolerance(double extent) {
    return 1e-9 * extent * extent;
}

// The unit tangent along +u at a vertex with unit normal n: dS/du made orthogonal to n; at a
// collapsed edge dS/du can vanish, then dS/dv x n (in the tangent plane) stands in.
glm::dvec3 unit_tangent(const glm::dvec3& du, const glm::dvec3& dv, const glm::dvec3& n,
                        double extent) {
    glm::dvec3 t = du - glm::dot(du, n) * n;
    if (!(glm::length(t) > 1e-12 * extent)) {
        t = glm::cross(dv, n);
    }
    const double len = glm::length(t);
    return len > 0.0 ? t / len : glm::dvec3(1.0, 0.0, 0.0);
}

// When a vertex is left to float. In float, dS/du and dS/dv are 4-term blends of row-curve
// values no larger than 3 x the patch extent e (the derivative of a cubic Bezier is at most 3
// times its control polygon's size), so each carries an error of at most about 8 roundings of
// 2^-24 x 3e = 1.4e-6 e. The unit normal then turns by at most 1.4e-6 e (|du| + |dv|) / |n| and
// the tangent by 1.4e-6 e / |du|. A vertex stays in float when
//   |du|^2 > k e^2            (|du| > 0.02 e: tangent error < 7e-5), and
//   |n|^2 > k e^2 (|du|^2 + |dv|^2)   (|n| > 0.014 e (|du| + |dv|): normal error < 1e-4),
// k = 4e-4; everything else (on the teapot: its collapsed edges, 0.3% of the vertices at 1e6)
// is redone in double. These are worst-case bounds; the errors observed are ~1e-6.
constexpr float keep_float = 4e-4F;

// The tessellator's per-level tables: the basis and its derivative at t_k = k / L (t_L exactly
// 1), in double (for the row curves) and rounded once to float (for the grid).
struct BasisTable {
    std::array<std::vector<double>, 4> b;
    std::array<std::vector<double>, 4> d;
    std::array<std::vector<float>, 4> bf;
    std::array<std::vector<float>, 4> df;
    explicit BasisTable(std::uint32_t level) {
        for (std::size_t c = 0; c < 4; ++c) {
            b[c].resize(std::size_t{level} + 1);
            d[c].resize(std::size_t{level} + 1);
        }
        for (std::uint32_t k = 0; k <= level; ++k) {
            double bk[4];
            double dk[4];
            bernstein(k == level ? 1.0 : static_cast<double>(k) / level, bk, dk);
            for (std::size_t c = 0; c < 4; ++c) {
                b[c][k] = bk[c];
                d[c][k] = dk[c];
            }
        }
        for (std::size_t c = 0; c < 4; ++c) {
            bf[c].assign(b[c].begin(), b[c].end());
            df[c].assign(d[c].begin(), d[c].end());
        }
    }
};

// Vertices per block of a grid row: the block's arrays (14 x 64 floats) stay in L1.
constexpr std::size_t block = 64;

// One block of a grid row, structure of arrays so that the loops over it vectorise.
struct RowBlock {
    float px[block], py[block], pz[block]; // S
    float ux[block], uy[block], uz[block]; // dS/du
    float vx[block], vy[block], vz[block]; // dS/dv
    float nx[block], ny[block], nz[block]; // the unit normal where `ok`
    float tx[block], ty[block], tz[block]; // the unit tangent where `ok`, when asked for
    std::uint32_t ok[block];               // 1 where well-conditioned, else 0
    std::uint32_t bad = 0;                 // how many are not
};

// Four floats written with one 16-byte store: compilers assemble the vector in registers.
void put4(float* out, float a, float b, float c, float d) {
    struct alignas(16) Four {
        float f[4];
    };
    const Four four{{a, b, c, d}};
    std::memcpy(out, &four, sizeof four);
}

// out[3k..3k+2] = (x[k], y[k], z[k]) for k < n: an array of vec3 from three arrays, four vertices
// at a time in three 16-byte stores (element by element it would be a store per float, and the
// stores would bound the tessellator).
void interleave(float* out, const float* x, const float* y, const float* z, std::uint32_t n) {
    std::uint32_t k = 0;
    for (; k + 4 <= n; k += 4, out += 12) {
        put4(out, x[k], y[k], z[k], x[k + 1]);
        put4(out + 4, y[k + 1], z[k + 1], x[k + 2], y[k + 2]);
        put4(out + 8, z[k + 2], x[k + 3], y[k + 3], z[k + 3]);
    }
    for (; k < n; ++k, out += 3) {
        out[0] = x[k];
        out[1] = y[k];
        out[2] = z[k];
    }
}

// Tessellates the patches of a set one at a time into `out` (sized by the caller).
class Tessellator {
public:
    Tessellator(const PatchSet& set, std::uint32_t level, MeshData& out)
        : set_(set), level_(level), row_(level + 1), basis_(level), out_(out),
          curves_(std::size_t{24} * row_), us_(row_) {
        const float inv = 1.0F / static_cast<float>(level);
        for (std::uint32_t i = 0; i <= level; ++i) {
            us_[i] = static_cast<float>(i) * inv;
        }
    }

    void patch(std::size_t p) {
        prepare(p);
        const std::size_t first = p * std::size_t{row_} * row_;
        for (std::uint32_t j = 0; j <= level_; ++j) {
            for (std::uint32_t i0 = 0; i0 < row_; i0 += block) {
                const std::uint32_t n = std::min<std::uint32_t>(block, row_ - i0);
                evaluate(j, i0, n);
                store(p, first + std::size_t{j} * row_ + i0, i0, j, n);
            }
        }
    }

private:
    // Per patch, in double: the box, the origin, the tolerances and the row curves (rounded to
    // float once: O(L) work per patch against the O(L^2) of the grid).
    void prepare(std::size_t p) {
        const Box box = patch_box(set_, p);
        extent_ = glm::length(box.hi - box.lo);
        origin_ = glm::vec3((box.lo + box.hi) * 0.5);
        threshold_ = keep_float * static_cast<float>(extent_ * extent_);
        std::array<glm::dvec3, 16> local;
        for (std::size_t k = 0; k < 16; ++k) {
            local[k] = glm::dvec3(set_.points[set_.patches[p][k]]) - glm::dvec3(origin_);
        }
        // Row r evaluated along u at every u_i and its u derivative: 4 rows x (x, y, z, dx, dy,
        // dz), row_ floats each, reused by every grid row of the patch.
        for (std::size_t r = 0; r < 4; ++r) {
            for (int a = 0; a < 3; ++a) {
                float* q = curve(r, static_cast<std::size_t>(a));
                float* dq = curve(r, static_cast<std::size_t>(3 + a));
                for (std::uint32_t i = 0; i < row_; ++i) {
                    double sum = 0.0;
                    double dsum = 0.0;
                    for (std::size_t c = 0; c < 4; ++c) {
                        sum += basis_.b[c][i] * local[4 * r + c][a];
                        dsum += basis_.d[c][i] * local[4 * r + c][a];
                    }
                    q[i] = static_cast<float>(sum);
                    dq[i] = static_cast<float>(dsum);
                }
            }
        }
    }

    float* curve(std::size_t r, std::size_t a) { return curves_.data() + (6 * r + a) * row_; }

    // S, dS/du, dS/dv and the unit normal of vertices (i0 .. i0 + n - 1, j).
    void evaluate(std::uint32_t j, std::uint32_t i0, std::uint32_t n) {
        RowBlock& b = block_;
        float bv[4];
        float dv[4];
        for (std::size_t r = 0; r < 4; ++r) {
            bv[r] = basis_.bf[r][j];
            dv[r] = basis_.df[r][j];
        }
        // Each attribute is sum_r w[r] * curves_[r][i]; one loop per output array keeps the
        // loops simple enough to vectorise.
        const auto combine = [&](float* out, std::size_t a, const float* w, float offset) {
            const float *c0 = curve(0, a) + i0, *c1 = curve(1, a) + i0;
            const float *c2 = curve(2, a) + i0, *c3 = curve(3, a) + i0;
            for (std::uint32_t k = 0; k < n; ++k) {
                out[k] = offset + (w[0] * c0[k] + w[1] * c1[k] + w[2] * c2[k] + w[3] * c3[k]);
            }
        };
        combine(b.px, 0, bv, origin_.x);
        combine(b.py, 1, bv, origin_.y);
        combine(b.pz, 2, bv, origin_.z);
        combine(b.ux, 3, bv, 0.0F);
        combine(b.uy, 4, bv, 0.0F);
        combine(b.uz, 5, bv, 0.0F);
        combine(b.vx, 0, dv, 0.0F);
        combine(b.vy, 1, dv, 0.0F);
        combine(b.vz, 2, dv, 0.0F);
        const float threshold = threshold_;
        std::uint32_t bad = 0;
        for (std::uint32_t k = 0; k < n; ++k) {
            const float cx = b.uy[k] * b.vz[k] - b.uz[k] * b.vy[k];
            const float cy = b.uz[k] * b.vx[k] - b.ux[k] * b.vz[k];
            const float cz = b.ux[k] * b.vy[k] - b.uy[k] * b.vx[k];
            const float len2 = cx * cx + cy * cy + cz * cz;
            const float du2 = b.ux[k] * b.ux[k] + b.uy[k] * b.uy[k] + b.uz[k] * b.uz[k];
            const float dv2 = b.vx[k] * b.vx[k] + b.vy[k] * b.vy[k] + b.vz[k] * b.vz[k];
            // Branch-free (`&`, no guard on the division) so that the loop vectorises. An
            // ill-conditioned vertex gets a placeholder normal here (inf or NaN where len2 is
            // 0), which store() replaces with the double one.
            const bool ok = (du2 > threshold) & (len2 > threshold * (du2 + dv2));
            const float inv = 1.0F / std::sqrt(len2);
            b.nx[k] = cx * inv;
            b.ny[k] = cy * inv;
            b.nz[k] = cz * inv;
            b.ok[k] = ok ? 1U : 0U;
            bad += ok ? 0U : 1U;
        }
        b.bad = bad;
        if (out_.tangents.empty()) {
            return;
        }
        // dS/du made orthogonal to the normal (unit_tangent() without its fallback: where `ok`,
        // |dS/du| > 0.02 extent, so the projection cannot vanish).
        for (std::uint32_t k = 0; k < n; ++k) {
            const float d = b.ux[k] * b.nx[k] + b.uy[k] * b.ny[k] + b.uz[k] * b.nz[k];
            const float tx = b.ux[k] - d * b.nx[k];
            const float ty = b.uy[k] - d * b.ny[k];
            const float tz = b.uz[k] - d * b.nz[k];
            const float inv = 1.0F / std::sqrt(tx * tx + ty * ty + tz * tz);
            b.tx[k] = tx * inv;
            b.ty[k] = ty * inv;
            b.tz[k] = tz * inv;
        }
    }

    // Writes the block's vertices; ill-conditioned ones get their normal in double.
    void store(std::size_t p, std::size_t first, std::uint32_t i0, std::uint32_t j,
               std::uint32_t n) {
        const RowBlock& b = block_;
        glm::vec3* position = out_.positions.data() + first;
        glm::vec3* normal = out_.normals.data() + first;
        interleave(glm::value_ptr(*position), b.px, b.py, b.pz, n);
        interleave(glm::value_ptr(*normal), b.nx, b.ny, b.nz, n);
        float* uv = glm::value_ptr(out_.uvs[first]);
        const float* us = us_.data() + i0;
        const float v = us_[j];
        std::uint32_t k = 0;
        for (; k + 2 <= n; k += 2) {
            put4(uv + 2 * k, us[k], v, us[k + 1], v);
        }
        if (k < n) {
            uv[2 * k] = us[k];
            uv[2 * k + 1] = v;
        }
        const bool tangents = !out_.tangents.empty();
        if (tangents) {
            float* tangent = glm::value_ptr(out_.tangents[first]);
            for (k = 0; k < n; ++k) {
                put4(tangent + 4 * k, b.tx[k], b.ty[k], b.tz[k], 1.0F);
            }
        }
        if (b.bad == 0) {
            return;
        }
        for (k = 0; k < n; ++k) {
            if (b.ok[k] != 0) {
                continue;
            }
            const double u = static_cast<double>(i0 + k) / level_;
            const double w = static_cast<double>(j) / level_;
            glm::dvec3 nd(0.0, 0.0, 1.0);
            bool found = false;
            const PatchSample s =
                normal_sample(set_, p, u, w, normal_tolerance(extent_), nd, found);
            if (!found) {
                nd = glm::dvec3(0.0, 0.0, 1.0);
            }
            // The position too: on a collapsed edge every vertex is then the same point, bit for
            // bit, as the double sums give it (float sums would scatter them by an ulp or two).
            position[k] = glm::vec3(s.position);
            normal[k] = glm::vec3(nd);
            if (tangents) {
                out_.tangents[first + k] =
                    glm::vec4(glm::vec3(unit_tangent(s.d_du, s.d_dv, nd, extent_)), 1.0F);
            }
        }
    }

    const PatchSet& set_;
    std::uint32_t level_;
    std::uint32_t row_;
    BasisTable basis_;
    MeshData& out_;
    std::vector<float> curves_;
    std::vector<float> us_; ///< k / L for k = 0..L, as float: the uvs
    RowBlock block_{};
    double extent_ = 0.0;
    glm::vec3 origin_{0.0F};
    float threshold_ = 0.0F; ///< keep_float x extent^2
};

} // namespace

PatchSample evaluate_patch(const PatchSet& set, std::size_t patch, double u, double v) {
    double bu[4], du[4], bv[4], dv[4];
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    PatchSample s{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    const auto& idx = set.patches[patch];
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            const glm::dvec3 p(set.points[idx[static_cast<std::size_t>(4 * r + c)]]);
            s.position += bv[r] * bu[c] * p;
            s.d_du += bv[r] * du[c] * p;
            s.d_dv += dv[r] * bu[c] * p;
        }
    }
    return s;
}

glm::dvec3 patch_normal(const PatchSet& set, std::size_t patch, double u, double v) {
    const double extent = patch_extent(set, patch);
    glm::dvec3 normal(0.0, 0.0, 1.0);
    bool found = false;
    (void)normal_sample(set, patch, u, v, normal_tolerance(extent), normal, found);
    return found ? normal : glm::dvec3(0.0, 0.0, 1.0);
}

MeshSizes bezier_sizes(std::size_t patch_count, std::uint32_t level) {
    const std::uint64_t l = level;
    const auto n = static_cast<std::uint64_t>(patch_count);
    return {n * (l + 1) * (l + 1), n * 6 * l * l};
}

void tessellate_into(MeshData& out, const PatchSet& set, std::uint32_t level, Tangents tangents) {
    detail::require_at_least("tessellate", "level", level, 1);
    for (std::size_t p = 0; p < set.patches.size(); ++p) {
        for (std::uint32_t index : set.patches[p]) {
            if (index >= set.points.size()) {
                detail::fail("tessellate", "expected control point indices < " +
                                               std::to_string(set.points.size()) + ", got " +
                                               std::to_string(index) + " in patch " +
                                               std::to_string(p));
            }
        }
    }
    const MeshSizes sizes = bezier_sizes(set.patches.size(), level);
    detail::require_representable("tessellate", sizes);
    detail::resize(out, sizes, tangents);

    Tessellator tessellator(set, level, out);
    const std::uint32_t row = level + 1;
    std::uint32_t* idx = out.indices.data();
    for (std::size_t p = 0; p < set.patches.size(); ++p) {
        tessellator.patch(p);
        idx = detail::grid_indices(idx, static_cast<std::uint32_t>(p * std::size_t{row} * row),
                                   level, level);
    }
}

MeshData tessellate(const PatchSet& set, std::uint32_t level, Tangents tangents) {
    MeshData out;
    tessellate_into(out, set, level, tangents);
    return out;
}

} // namespace orrery::geometry
