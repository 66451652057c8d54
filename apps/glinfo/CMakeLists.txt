add_executable(orrery-glinfo main.cpp)
target_link_libraries(orrery-glinfo PRIVATE orrery::render orrery::stage orrery::warnings)
