#pragma once
// Properties every fuzz target checks beyond "no crash, no sanitizer report": a failing check
// prints what broke and aborts, which libFuzzer records as a crash with its input.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <glm/mat4x4.hpp>

#include <orrery/geometry/input_text.hpp>
#include <orrery/geometry/mesh.hpp>
#include <orrery/geometry/result.hpp>

namespace orrery::fuzz {

[[noreturn]] inline void broken(const char* what, std::string_view detail = {}) {
    std::fprintf(stderr, "fuzz property broken: %s %.*s\n", what, static_cast<int>(detail.size()),
                 detail.data());
    std::abort();
}

inline void require(bool ok, const char* what, std::string_view detail = {}) {
    if (!ok) {
        broken(what, detail);
    }
}

/// A clean Error: names the file it was given, a line >= 0, a short message that is printable
/// UTF-8 (input is quoted clipped and escaped, never copied raw or whole).
inline void check_error(const Error& e, std::string_view file) {
    require(e.file == file, "the error does not name the input", e.file);
    require(e.line >= 0, "negative line");
    require(!e.message.empty(), "empty message");
    require(e.message.size() < 2000, "message longer than 2000 bytes", e.message.substr(0, 200));
    require(geometry::printable(e.message, e.message.size()) == e.message, "message has raw bytes",
            e.message);
}

inline bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

/// A mesh a reader accepted: the MeshData invariants hold and every value is finite.
inline void check_mesh(const geometry::MeshData& mesh) {
    require(geometry::validate(mesh).ok(), "accepted mesh fails validate()");
    const auto all_finite = [](const auto& values) {
        for (const auto& v : values) {
            for (int k = 0; k < v.length(); ++k) {
                if (!std::isfinite(v[k])) {
                    return false;
                }
            }
        }
        return true;
    };
    require(all_finite(mesh.positions) && all_finite(mesh.normals) && all_finite(mesh.uvs) &&
                all_finite(mesh.tangents),
            "accepted mesh has a non-finite value");
}

} // namespace orrery::fuzz
