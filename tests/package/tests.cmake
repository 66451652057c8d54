# Registers the Debian package's test (label build), included by tests/CMakeLists.txt:
# `cpack -G DEB` in this build tree (a fixture), then the .deb's fields and contents checked and
# its unpacked programs run (tests/package/run.cmake). Both skip, saying why, without cpack or
# dpkg-deb. The package of record is made from the release preset (docs/install.md).
if(NOT TARGET engine OR NOT TARGET generator OR NOT TARGET orrery-glinfo OR NOT TARGET orrery-compare)
    return()
endif()
set(_package_script "${CMAKE_SOURCE_DIR}/tests/package/run.cmake")
add_test(NAME "package: cpack -G DEB"
    COMMAND ${CMAKE_COMMAND} -DSTEP=cpack -DBUILD=${CMAKE_BINARY_DIR} -DCPACK=${CMAKE_CPACK_COMMAND}
            -P ${_package_script})
set_tests_properties("package: cpack -G DEB" PROPERTIES
    LABELS "cpu;build;package" FIXTURES_SETUP orrery_deb SKIP_REGULAR_EXPRESSION "SKIP:")
add_test(NAME "package: the unpacked .deb runs engine --version and a headless render"
    COMMAND ${CMAKE_COMMAND} -DSTEP=check -DBUILD=${CMAKE_BINARY_DIR} -DVERSION=${PROJECT_VERSION}
            -DWORK=${CMAKE_BINARY_DIR}/tests/package -P ${_package_script})
set_tests_properties("package: the unpacked .deb runs engine --version and a headless render"
    PROPERTIES LABELS "gl;build;package" FIXTURES_REQUIRED orrery_deb
    SKIP_REGULAR_EXPRESSION "SKIP:")
