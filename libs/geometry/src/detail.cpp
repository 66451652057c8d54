#include "detail.hpp"

#include <charconv>
#include <numbers>

namespace orrery::geometry::detail {

std::string show(float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return std::string(text, end);
}

void fail(const char* function, const std::string& what) {
    throw PreconditionError(std::string("geometry::") + function + "(): " + what);
}

void require_positive(const char* function, const char* name, float value) {
    if (!std::isfinite(value) || !(value > 0.0f)) {
        fail(function, std::string("expected finite ") + name + " > 0, got " + show(value));
    }
}

void require_at_least(const char* function, const char* name, std::uint32_t value,
                      std::uint32_t minimum) {
    if (value < minimum) {
        fail(function, std::string("expected ") + name + " >= " + std::to_string(minimum) +
                           ", got " + std::to_string(value));
    }
}

void require_representable(const char* function, MeshSizes sizes) {
    constexpr std::uint64_t limit = std::numeric_limits<std::uint32_t>::max();
    if (sizes.vertices > limit || sizes.indices > limit) {
        fail(function, "mesh too large: " + std::to_string(sizes.vertices) + " vertices and " +
                           std::to_string(sizes.indices) +
                           " indices, at most 4294967295 of each fit 32-bit indices");
    }
}

void resize(MeshData& out, MeshSizes sizes, Tangents tangents) {
    const auto n = static_cast<std::size_t>(sizes.vertices);
    out.positions.resize(n);
    out.normals.resize(n);
    out.uvs.resize(n);
    out.tangents.resize(tangents == Tangents::Yes ? n : 0);
    out.indices.resize(static_cast<std::size_t>(sizes.indices));
}

std::uint32_t* grid_indices(std::uint32_t* out, std::uint32_t base, std::uint32_t nu,
                            std::uint32_t nv, Diagonal diagonal) {
    const std::uint32_t row = nu + 1;
    if (diagonal == Diagonal::Falling) {
        for (std::uint32_t j = 0; j < nv; ++j) {
            const std::uint32_t r0 = base + j * row;
            const std::uint32_t r1 = r0 + row;
            for (std::uint32_t i = 0; i < nu; ++i) {
                out[0] = r0 + i;
                out[1] = r0 + i + 1;
                out[2] = r1 + i;
                out[3] = r0 + i + 1;
                out[4] = r1 + i + 1;
                out[5] = r1 + i;
                out += 6;
            }
        }
        return out;
    }
    for (std::uint32_t j = 0; j < nv; ++j) {
        const std::uint32_t r0 = base + j * row;
        const std::uint32_t r1 = r0 + row;
        for (std::uint32_t i = 0; i < nu; ++i) {
            out[0] = r0 + i;
            out[1] = r0 + i + 1;
            out[2] = r1 + i + 1;
            out[3] = r0 + i;
            out[4] = r1 + i + 1;
            out[5] = r1 + i;
            out += 6;
        }
    }
    return out;
}

void CircleTable::build(std::uint32_t n, double offset) {
    sin.resize(std::size_t{n} + 1);
    cos.resize(std::size_t{n} + 1);
    const double step = 2.0 * std::numbers::pi / static_cast<double>(n);
    for (std::uint32_t k = 0; k < n; ++k) {
        const double a = (static_cast<double>(k) + offset) * step;
        sin[k] = static_cast<float>(std::sin(a));
        cos[k] = static_cast<float>(std::cos(a));
    }
    if (offset == 0.0) {
        sin[n] = sin[0];
        cos[n] = cos[0];
    } else {
        const double a = (static_cast<double>(n) + offset) * step;
        sin[n] = static_cast<float>(std::sin(a));
        cos[n] = static_cast<float>(std::cos(a));
    }
}

void symmetric_steps(std::vector<float>& out, float length, std::uint32_t n) {
    out.resize(std::size_t{n} + 1);
    const double len = static_cast<double>(length);
    for (std::uint32_t k = 0; k <= n / 2; ++k) {
        const auto v =
            static_cast<float>(-0.5 * len + len * static_cast<double>(k) / static_cast<double>(n));
        out[k] = v;
        out[n - k] = -v;
    }
    if (n % 2 == 0) {
        out[n / 2] = 0.0f;
    }
}

} // namespace orrery::geometry::detail
