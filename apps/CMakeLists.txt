# Each program needs some libraries; a partial build (ORRERY_LIBS) simply skips the others.
function(orrery_app_if dir)
    foreach(lib IN LISTS ARGN)
        if(NOT lib IN_LIST ORRERY_ENABLED_LIBS)
            message(STATUS "apps/${dir}: skipped (needs ${lib})")
            return()
        endif()
    endforeach()
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
        add_subdirectory(${dir})
    endif()
endfunction()

orrery_app_if(generator geometry)
orrery_app_if(glinfo render)
# The engine grows with the libraries: scene for --check/--inspect, render and postfx for pictures.
orrery_app_if(engine scene)
orrery_app_if(demo-assets render)
# The engine's window mode and its pure, testable parts (cameras): apps/engine/interactive.cmake.
if("geometry" IN_LIST ORRERY_ENABLED_LIBS)
    include(engine/interactive.cmake)
endif()
