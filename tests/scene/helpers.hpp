#pragma once
// Helpers of the scene tests: the suite's scratch files (tests/support) and scene maths.

#include <orrery/testing/files.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace orrery::scene::test {

using orrery::testing::scene_text;
using orrery::testing::scratch_dir;
using orrery::testing::touch;
using orrery::testing::write_text;

/// Where the object-space origin lands.
inline glm::vec3 origin_of(const glm::mat4& m) {
    return glm::vec3(m[3]);
}

} // namespace orrery::scene::test
