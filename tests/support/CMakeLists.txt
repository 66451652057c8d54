# orrery::test_support: what every test folder shares, so no test includes another folder's files.
#   <orrery/testing/image_compare.hpp>  compare_images(), side_by_side(), crop(): one image metric
#   <orrery/testing/golden.hpp>         check_golden() with ORRERY_BLESS=1 re-blessing
#   <orrery/testing/png.hpp>            PNG files for goldens and debugging output
#   <orrery/testing/run.hpp>            run_program(): a program's status, stdout, stderr, timeout
#   <orrery/testing/xvfb.hpp>           XvfbServer: an X server of the test's own
# orrery_add_test() links it and adds main.cpp (CPU tests) or gl_main.cpp (GL and window tests:
# any GL error the driver reports fails the test).
find_package(doctest REQUIRED)
add_library(orrery_test_support INTERFACE)
add_library(orrery::test_support ALIAS orrery_test_support)
target_include_directories(orrery_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(orrery_test_support INTERFACE doctest::doctest)
target_sources(orrery_test_support INTERFACE
    ${CMAKE_CURRENT_SOURCE_DIR}/run.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/xvfb.cpp)
if(TARGET orrery::render)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(TEST_STB REQUIRED IMPORTED_TARGET stb)
    target_link_libraries(orrery_test_support INTERFACE orrery::render PkgConfig::TEST_STB)
endif()
set(ORRERY_TEST_MAIN "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp" CACHE INTERNAL "")
set(ORRERY_TEST_GL_MAIN "${CMAKE_CURRENT_SOURCE_DIR}/gl_main.cpp" CACHE INTERNAL "")
