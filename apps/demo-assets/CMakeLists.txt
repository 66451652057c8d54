# orrery-demo-assets: generates the demo scene's textures and asteroid belt at build time
# (scenes/CMakeLists.txt runs it). The logic is a library so that tests/app can test it.
find_package(CLI11 REQUIRED)
add_library(orrery_demo_assets STATIC belt.cpp procedural.cpp)
target_include_directories(orrery_demo_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orrery_demo_assets PUBLIC orrery::render PRIVATE orrery::warnings)

add_executable(orrery-demo-assets main.cpp)
target_link_libraries(orrery-demo-assets PRIVATE orrery_demo_assets CLI11::CLI11 orrery::warnings)
