# A project of a user's own, outside the Orrery tree: it finds the installed Orrery with
# find_package and nothing else. tests/consumer/run.cmake installs Orrery into a temporary prefix
# and builds this twice:
#   -DPART=geometry   find_package(orrery 0.2 REQUIRED COMPONENTS geometry): tessellates a sphere
#                     and checks its counts (configured with a guard that forbids every package
#                     but GLM, so the config must not look for more);
#   -DPART=render     all five components: renders a scene of one lit sphere headless to a PNG.
cmake_minimum_required(VERSION 3.25)
project(orrery_consumer LANGUAGES CXX)

set(PART "geometry" CACHE STRING "geometry or render")
if(PART STREQUAL "geometry")
    find_package(orrery 0.2 REQUIRED COMPONENTS geometry)
    if(TARGET orrery::render OR TARGET orrery::scene)
        message(FATAL_ERROR "COMPONENTS geometry loaded more than orrery::geometry")
    endif()
    add_executable(consumer geometry_main.cpp)
    target_link_libraries(consumer PRIVATE orrery::geometry)
elseif(PART STREQUAL "render")
    find_package(orrery 0.2 REQUIRED COMPONENTS geometry scene render postfx stage)
    add_executable(consumer render_main.cpp)
    target_link_libraries(consumer PRIVATE orrery::stage orrery::render orrery::geometry)
else()
    message(FATAL_ERROR "PART must be geometry or render, got '${PART}'")
endif()
set_target_properties(consumer PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
# run.cmake checks that this is the temporary prefix's orrery, not one installed on the machine.
file(WRITE "${CMAKE_BINARY_DIR}/orrery_dir.txt" "${orrery_DIR}")
