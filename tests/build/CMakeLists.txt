# Build-system checks. The geometry-only configuration must not look for any GL, windowing or XML
# package: guard.cmake turns such a lookup into a configure error, and this test configures a fresh
# geometry-only tree with it injected.
add_test(NAME "build: geometry configures without GL or XML packages"
    COMMAND ${CMAKE_COMMAND}
        -S ${CMAKE_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/geometry-only
        -G ${CMAKE_GENERATOR}
        -DORRERY_LIBS=geometry
        -DORRERY_BUILD_BENCHMARKS=OFF
        -DCMAKE_PROJECT_TOP_LEVEL_INCLUDES=${CMAKE_CURRENT_SOURCE_DIR}/guard.cmake)
set_tests_properties("build: geometry configures without GL or XML packages" PROPERTIES
    LABELS "cpu;build"
    FAIL_REGULAR_EXPRESSION "looked for a forbidden package")

# The scene library needs XML but no GL: a scene-only tree must not look for OSMesa, OpenGL, GLFW,
# Dear ImGui or the glad generator (checked in the configured cache, which also sees pkg-config).
add_test(NAME "build: scene configures without GL packages"
    COMMAND ${CMAKE_COMMAND}
        -DSOURCE=${CMAKE_SOURCE_DIR} -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/scene-only
        -DGENERATOR=${CMAKE_GENERATOR} -DLIBS=scene
        "-DFORBIDDEN=OSMESA|EGL_|IMGUI|GLFW|glfw3|OPENGL|OpenGL|ORRERY_GLAD|GLSLANG"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/configure_without.cmake)
set_tests_properties("build: scene configures without GL packages" PROPERTIES LABELS "cpu;build")

# Every public header of every library compiles on its own (it includes what it uses), and twice
# (#pragma once holds): one generated translation unit per header, all in one object library that
# is part of the normal build. The test rebuilds it, so a header made dependent on its includer
# fails here even when every .cpp happens to include something first.
set(_header_sources "")
foreach(lib IN LISTS ORRERY_ENABLED_LIBS)
    file(GLOB_RECURSE _headers RELATIVE "${CMAKE_SOURCE_DIR}/libs/${lib}/include"
         CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/libs/${lib}/include/*.hpp")
    foreach(header IN LISTS _headers)
        string(MAKE_C_IDENTIFIER "${header}" _id)
        set(_tu "${CMAKE_CURRENT_BINARY_DIR}/headers/${_id}.cpp")
        file(CONFIGURE OUTPUT "${_tu}"
             CONTENT "#include <${header}>\n#include <${header}>\n" @ONLY)
        list(APPEND _header_sources "${_tu}")
    endforeach()
endforeach()
add_library(orrery_header_check OBJECT ${_header_sources})
foreach(lib IN LISTS ORRERY_ENABLED_LIBS)
    target_link_libraries(orrery_header_check PRIVATE orrery::${lib})
endforeach()
target_link_libraries(orrery_header_check PRIVATE orrery::warnings)
add_test(NAME "build: every public header compiles alone"
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target orrery_header_check)
set_tests_properties("build: every public header compiles alone" PROPERTIES LABELS "cpu;build")

# No doctest test name may hold a ';': doctest_discover_tests passes the names to ctest as a CMake
# list, which cuts such a name in two, and ctest then runs neither half's case yet reports a pass.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    add_test(NAME "build: no test name holds a semicolon"
        COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/scripts/check-test-names.py
            ${CMAKE_SOURCE_DIR}/tests)
    set_tests_properties("build: no test name holds a semicolon" PROPERTIES LABELS "cpu;build")
endif()
