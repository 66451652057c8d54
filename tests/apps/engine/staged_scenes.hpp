// What the engine's GL tests that render the staged course scenes need: the engine program and
// the staged phase-4 scenes (tests/CMakeLists.txt stages them from ORRERY_CONFORMANCE_DIR).
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

namespace orrery::test {

inline const std::string engine_program = ORRERY_PROGRAM_ENGINE;
inline const std::filesystem::path staged_scenes = ORRERY_STAGED_CONFORMANCE_DIR;

/// True when both are there; otherwise says, as the test's message, why the test is skipped.
inline bool engine_and_staged_scenes() {
    if (engine_program.empty()) {
        MESSAGE("skipped: the engine is not part of this build");
        return false;
    }
    if (staged_scenes.empty() ||
        !std::filesystem::exists(staged_scenes / "phase4" / "test_4_1.xml")) {
        MESSAGE("skipped: no staged conformance scenes (ORRERY_CONFORMANCE_DIR absent)");
        return false;
    }
    return true;
}

} // namespace orrery::test
