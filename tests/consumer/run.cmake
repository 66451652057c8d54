# The consumer test's steps (tests/consumer/tests.cmake registers them):
#   cmake -DSTEP=install -DBUILD=<orrery build> -DPREFIX=<temporary prefix> -P run.cmake
#   cmake -DSTEP=geometry|render -DPREFIX=... -DWORK=<folder> -DGENERATOR=... -DGUARD=<file>
#         -DCXX=... -DBUILD_TYPE=... -DCXX_FLAGS=... -DLINKER_FLAGS=... -P run.cmake
# install: `cmake --install` into a fresh prefix. geometry/render: configure, build and run
# tests/consumer against that prefix (geometry under GUARD, which forbids every package but GLM).
cmake_minimum_required(VERSION 3.25)

function(run what)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "consumer: ${what} failed (${status}):\n${out}\n${err}")
    endif()
    message(STATUS "${what}: ok\n${out}")
endfunction()

if(STEP STREQUAL "install")
    file(REMOVE_RECURSE "${PREFIX}")
    run("cmake --install into ${PREFIX}" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}")
    return()
endif()

if(NOT EXISTS "${PREFIX}")
    message(FATAL_ERROR "consumer: no installed prefix ${PREFIX} (the install step failed)")
endif()
get_filename_component(source "${CMAKE_CURRENT_LIST_DIR}" ABSOLUTE)
set(binary "${WORK}/${STEP}")
file(REMOVE_RECURSE "${binary}")
set(configure ${CMAKE_COMMAND} -S "${source}" -B "${binary}" -G "${GENERATOR}" -DPART=${STEP}
    "-DCMAKE_PREFIX_PATH=${PREFIX}" "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
if(STEP STREQUAL "geometry")
    list(APPEND configure "-DCMAKE_PROJECT_TOP_LEVEL_INCLUDES=${GUARD}")
endif()
run("configure the ${STEP} consumer" ${configure})
file(READ "${binary}/orrery_dir.txt" found)
file(REAL_PATH "${PREFIX}" real_prefix)
file(REAL_PATH "${found}" real_found)
string(FIND "${real_found}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
    message(FATAL_ERROR "consumer: found orrery in ${found}, not in the prefix ${PREFIX}")
endif()
run("build the ${STEP} consumer" ${CMAKE_COMMAND} --build "${binary}")
if(STEP STREQUAL "geometry")
    run("run the geometry consumer" "${binary}/consumer")
else()
    run("run the render consumer" "${binary}/consumer" "${binary}/sphere.png")
endif()
