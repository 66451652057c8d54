#include "detail.hpp"

#include <array>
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
    // The six corners of cell (i, j) relative to vertex (i, j), and those of two neighbouring
    // cells (the second's are the first's + 1): a pair is 12 indices, three 16-byte stores of a
    // constant plus the cell's vertex, where one cell at a time is six 4-byte stores.
    const std::array<std::uint32_t, 6> cell =
        diagonal == Diagonal::Falling
            ? std::array<std::uint32_t, 6>{0, 1, row, 1, row + 1, row}
            : std::array<std::uint32_t, 6>{0, 1, row + 1, 0, row + 1, row};
    std::array<std::uint32_t, 12> pair{};
    for (std::size_t c = 0; c < 6; ++c) {
        pair[c] = cell[c];
        pair[6 + c] = cell[c] + 1;
    }
    for (std::uint32_t j = 0; j < nv; ++j) {
        const std::uint32_t r0 = base + j * row;
        std::uint32_t i = 0;
        for (; i + 2 <= nu; i += 2, out += 12) {
            for (std::size_t c = 0; c < 12; ++c) {
                out[c] = pair[c] + (r0 + i);
            }
        }
        if (i < nu) {
            for (std::size_t c = 0; c < 6; ++c) {
                out[c] = cell[c] + (r0 + i);
            }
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
