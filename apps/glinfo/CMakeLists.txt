add_executable(orrery-glinfo main.cpp)
target_link_libraries(orrery-glinfo PRIVATE orrery::render orrery::stage orrery::warnings)
target_compile_definitions(orrery-glinfo PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
