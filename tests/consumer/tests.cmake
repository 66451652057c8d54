# Registers the consumer test (label build), included by tests/CMakeLists.txt: Orrery installed
# into a temporary prefix (a fixture), then tests/consumer configured, built and run against it,
# once with the geometry component alone and once with all five (a headless PNG of one sphere).
set(_consumer_prefix "${CMAKE_BINARY_DIR}/tests/consumer/prefix")
set(_consumer_args
    -DPREFIX=${_consumer_prefix} -DWORK=${CMAKE_BINARY_DIR}/tests/consumer
    -DGENERATOR=${CMAKE_GENERATOR} -DGUARD=${CMAKE_SOURCE_DIR}/tests/build/guard.cmake
    -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
set(_consumer_script "${CMAKE_SOURCE_DIR}/tests/consumer/run.cmake")

add_test(NAME "consumer: cmake --install into a temporary prefix"
    COMMAND ${CMAKE_COMMAND} -DSTEP=install -DBUILD=${CMAKE_BINARY_DIR} ${_consumer_args}
            -P ${_consumer_script})
set_tests_properties("consumer: cmake --install into a temporary prefix" PROPERTIES
    LABELS "cpu;build" FIXTURES_SETUP orrery_installed)

add_test(NAME "consumer: find_package(orrery COMPONENTS geometry) with GLM and tinygltf only"
    COMMAND ${CMAKE_COMMAND} -DSTEP=geometry ${_consumer_args} -P ${_consumer_script})
set_tests_properties("consumer: find_package(orrery COMPONENTS geometry) with GLM and tinygltf only" PROPERTIES
    LABELS "cpu;build" FIXTURES_REQUIRED orrery_installed
    FAIL_REGULAR_EXPRESSION "looked for a forbidden package")

if("stage" IN_LIST ORRERY_ENABLED_LIBS)
    add_test(NAME "consumer: all five components render a sphere headless"
        COMMAND ${CMAKE_COMMAND} -DSTEP=render ${_consumer_args} -P ${_consumer_script})
    set_tests_properties("consumer: all five components render a sphere headless" PROPERTIES
        LABELS "gl;build" FIXTURES_REQUIRED orrery_installed)
endif()
