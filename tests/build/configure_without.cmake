# cmake -DSOURCE=.. -DBINARY=.. -DGENERATOR=.. -DLIBS=scene -DFORBIDDEN=<regex> -P configure_without.cmake
# Configures a fresh tree with only ORRERY_LIBS=${LIBS} and fails if the cache shows that any
# package matching FORBIDDEN (a regex on cache entry names) was looked up. Complements guard.cmake,
# which cannot intercept pkg_check_modules.
file(REMOVE_RECURSE "${BINARY}")
execute_process(
    COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -G ${GENERATOR} -DORRERY_LIBS=${LIBS}
            -DORRERY_BUILD_BENCHMARKS=OFF
    RESULT_VARIABLE result OUTPUT_QUIET ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "configuring ORRERY_LIBS=${LIBS} failed:\n${errors}")
endif()
file(STRINGS "${BINARY}/CMakeCache.txt" entries REGEX "^[A-Za-z0-9_]+:")
foreach(entry IN LISTS entries)
    if(entry MATCHES "^(${FORBIDDEN})")
        message(FATAL_ERROR "ORRERY_LIBS=${LIBS} looked for a forbidden package: ${entry}")
    endif()
endforeach()
message(STATUS "ORRERY_LIBS=${LIBS}: no lookup matching ${FORBIDDEN}")
