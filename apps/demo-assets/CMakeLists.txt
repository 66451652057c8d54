# orrery-demo-assets: generates the demo scene's textures and asteroid belt at build time
# (scenes/CMakeLists.txt runs it), with libs/demo; writes the PNGs through libs/stage.
find_package(CLI11 CONFIG REQUIRED)
add_executable(orrery-demo-assets main.cpp)
target_link_libraries(orrery-demo-assets PRIVATE orrery::demo orrery::stage CLI11::CLI11
                                                 orrery::warnings)
