# generator: the course's command line over orrery::geometry. Hand-written argument parsing, so the
# geometry-only configuration needs no package beyond GLM.
add_executable(generator main.cpp)
target_link_libraries(generator PRIVATE orrery::geometry orrery::warnings)
set_target_properties(generator PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_compile_definitions(generator PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
