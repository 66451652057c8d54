# orrery-compare: a rendered picture against a reference screenshot with the conformance metric
# (<orrery/stage/compare.hpp>, docs/CONFORMANCE.md): argument parsing and reporting only.
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
add_executable(orrery-compare main.cpp)
target_compile_definitions(orrery-compare PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(orrery-compare PRIVATE orrery::stage CLI11::CLI11 fmt::fmt orrery::warnings)
set_target_properties(orrery-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
