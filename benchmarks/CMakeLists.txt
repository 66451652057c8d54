foreach(lib IN LISTS ORRERY_ENABLED_LIBS)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt")
        add_subdirectory(${lib})
    endif()
endforeach()
# The programs' own benchmarks (the demo's frame time).
if(ORRERY_BUILD_APPS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt")
    add_subdirectory(app)
endif()
