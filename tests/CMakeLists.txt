foreach(lib IN LISTS ORRERY_ENABLED_LIBS)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt")
        add_subdirectory(${lib})
    endif()
endforeach()
# Apps and build-system checks (need the programs or the whole tree).
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt" AND ORRERY_BUILD_APPS)
    add_subdirectory(apps)
endif()
add_subdirectory(build)
# The programs' own logic: cameras, reload, demo assets, the window (label window, under Xvfb).
if(ORRERY_BUILD_APPS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt")
    add_subdirectory(app)
endif()
