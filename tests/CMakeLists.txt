# The test suite mirrors the house: tests/<lib>/ for each library, tests/apps/<program>/ for the
# programs, tests/build/ for the build system; tests/support/ is what they share and tests/data/
# the scene files more than one folder uses.
add_subdirectory(support)
add_subdirectory(data)
foreach(lib IN LISTS ORRERY_ENABLED_LIBS)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt")
        add_subdirectory(${lib})
    endif()
endforeach()
if(ORRERY_BUILD_APPS)
    add_subdirectory(apps)
endif()
add_subdirectory(build)
# Orrery as a user's project sees it: installed, then found with find_package (tests/consumer).
include(consumer/tests.cmake)
# The Debian package, made by cpack and run unpacked (tests/package).
include(package/tests.cmake)
