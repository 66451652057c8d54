# Scenes more than one test folder uses, assembled in the build tree next to generated models.
#   ORRERY_WINDOW_SCENE  window_test.xml: an emissive red sphere and a lit white one;
#                        tests/stage, tests/viewer and tests/apps/engine draw it
if(NOT TARGET generator)
    return()
endif()
set(_dir "${CMAKE_CURRENT_BINARY_DIR}/window-scene")
add_custom_command(OUTPUT "${_dir}/sphere.3d"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${_dir}"
    COMMAND generator sphere 1 32 16 "${_dir}/sphere.3d"
    DEPENDS generator VERBATIM)
add_custom_command(OUTPUT "${_dir}/window_test.xml"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/window_test.xml"
            "${_dir}/window_test.xml"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/window_test.xml" VERBATIM)
add_custom_target(orrery_window_scene ALL DEPENDS "${_dir}/sphere.3d" "${_dir}/window_test.xml")
set(ORRERY_WINDOW_SCENE "${_dir}/window_test.xml" CACHE INTERNAL "The window tests' scene")
