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

#   ORRERY_MODELS_SCENE  models/models_scene.xml: an OBJ with MTL and texture, a textured .glb
#                        and the generator's primitives; tests/stage's golden test and the
#                        README's "Your own models" picture
set(_models "${CMAKE_CURRENT_BINARY_DIR}/models-scene")
set(_model_sources models_scene.xml house.obj house.mtl textures/bricks.png tile.glb)
set(_model_outputs "")
foreach(_file IN LISTS _model_sources)
    add_custom_command(OUTPUT "${_models}/${_file}"
        COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/models/${_file}"
                "${_models}/${_file}"
        DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/models/${_file}" VERBATIM)
    list(APPEND _model_outputs "${_models}/${_file}")
endforeach()
add_custom_command(OUTPUT "${_models}/sphere.3d" "${_models}/box.3d"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${_models}"
    COMMAND generator sphere 1 48 24 "${_models}/sphere.3d"
    COMMAND generator box 1 1 "${_models}/box.3d"
    DEPENDS generator VERBATIM)
add_custom_target(orrery_models_scene ALL DEPENDS ${_model_outputs} "${_models}/sphere.3d"
                                                  "${_models}/box.3d")
set(ORRERY_MODELS_SCENE "${_models}/models_scene.xml" CACHE INTERNAL
    "The models golden test's scene")
