cmake_minimum_required(VERSION 3.25)
project(Orrery VERSION 0.2.0 DESCRIPTION "C++20 scene engine: generator, XML scenes, OpenGL 4.5 renderer"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ORRERY_BUILD_TESTS "Build the doctest suites" ON)
option(ORRERY_BUILD_GL_TESTS "Build the GL tests (label gl, need OSMesa)" ON)
option(ORRERY_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(ORRERY_BUILD_APPS "Build the programs in apps/" ON)
option(ORRERY_WARNINGS_AS_ERRORS "Turn compiler warnings into errors (CI)" OFF)
set(ORRERY_LIBS "geometry;scene;render;postfx;stage;viewer;demo" CACHE STRING
    "Libraries to build; dependencies are added automatically (e.g. 'geometry' alone needs no GL or XML)")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(OrreryWarnings)
include(OrreryLibraries)
include(OrreryTesting)
include(OrreryFuzzing)

# Resolve the dependency closure of the requested libraries (the napkin DAG, docs/ARCHITECTURE.md:
# geometry <- scene; geometry <- render <- postfx; scene + postfx <- stage <- viewer;
# render <- demo).
orrery_resolve_libraries("${ORRERY_LIBS}" ORRERY_ENABLED_LIBS)
message(STATUS "Orrery libraries: ${ORRERY_ENABLED_LIBS}")

find_package(glm REQUIRED)

foreach(lib IN LISTS ORRERY_ENABLED_LIBS)
    add_subdirectory(libs/${lib})
endforeach()

if(ORRERY_BUILD_APPS)
    add_subdirectory(apps)
    # The demo scene, built from the programs above into build/<preset>/scenes/.
    add_subdirectory(scenes)
endif()
include(OrreryConformance) # after apps: stages the course scenes with generated models

# Install rules, the package config (find_package(orrery)) and the .deb (cpack -G DEB).
include(OrreryInstall)
include(OrreryPackage)

if(ORRERY_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(ORRERY_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

if(ORRERY_BUILD_FUZZERS)
    enable_testing()
    add_subdirectory(tests/fuzz)
endif()
