# The OpenGL loader, generated at configure time by Debian's glad 2 (python3-glad) into the build tree.
# It is never committed. --reproducible makes glad use its bundled Khronos XML instead of downloading.
# Orrery targets OpenGL 4.5 core (what Mesa's llvmpipe offers through OSMesa on Debian 12).
include(GNUInstallDirs)
set(ORRERY_GL_VERSION "4.5" CACHE STRING "OpenGL core version the glad loader is generated for")

find_program(ORRERY_GLAD_EXECUTABLE glad REQUIRED DOC "glad 2 generator (Debian: python3-glad)")
set(_glad_dir "${CMAKE_BINARY_DIR}/glad")
set(_glad_stamp "${_glad_dir}/stamp-${ORRERY_GL_VERSION}")
if(NOT EXISTS "${_glad_stamp}")
    file(REMOVE_RECURSE "${_glad_dir}")
    execute_process(
        COMMAND ${ORRERY_GLAD_EXECUTABLE} --api gl:core=${ORRERY_GL_VERSION} --reproducible --quiet
                --out-path ${_glad_dir} c
        RESULT_VARIABLE _glad_result OUTPUT_VARIABLE _glad_out ERROR_VARIABLE _glad_err)
    if(NOT _glad_result EQUAL 0 OR NOT EXISTS "${_glad_dir}/src/gl.c")
        message(FATAL_ERROR "glad failed to generate the GL ${ORRERY_GL_VERSION} loader:\n${_glad_err}")
    endif()
    file(WRITE "${_glad_stamp}" "")
endif()

add_library(orrery_glad STATIC "${_glad_dir}/src/gl.c")
add_library(orrery::glad ALIAS orrery_glad)
# Installed with orrery::render (its tests and users call GL through it), under include/orrery/glad
# so that its KHR/khrplatform.h cannot collide with libegl-dev's.
target_include_directories(orrery_glad SYSTEM PUBLIC
    $<BUILD_INTERFACE:${_glad_dir}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/orrery/glad>)
set_target_properties(orrery_glad PROPERTIES EXPORT_NAME glad)
set_target_properties(orrery_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
