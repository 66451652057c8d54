# Stages the course's conformance data for the scene and render tests:
#   ${CMAKE_BINARY_DIR}/conformance/{phase1,phase2,phase3,phase4,phase4-course,patches}
# holding copies of the official XMLs, screenshots, textures and notes (build tree only, never the
# repository) plus, in every phase folder, the model files the scenes name, made by the generator
# with the commands of MANIFEST.md. Target `orrery_conformance_data` (part of ALL) does the work;
# ORRERY_STAGED_CONFORMANCE_DIR names the folder, or is empty when nothing can be staged (no
# reference data, or no generator in this configuration).

set(ORRERY_STAGED_CONFORMANCE_DIR "" CACHE INTERNAL "Staged conformance scenes with their models")
if(NOT IS_DIRECTORY "${ORRERY_CONFORMANCE_DIR}" OR NOT TARGET generator)
    message(STATUS "Conformance data: not staged (needs ORRERY_CONFORMANCE_DIR and the generator)")
    return()
endif()

set(_stage "${CMAKE_BINARY_DIR}/conformance")
set(_outputs "")

# The official files, copied as they are.
foreach(_dir IN ITEMS phase1 phase2 phase3 phase4 patches)
    file(GLOB _files LIST_DIRECTORIES false "${ORRERY_CONFORMANCE_DIR}/${_dir}/*")
    foreach(_file IN LISTS _files)
        get_filename_component(_name "${_file}" NAME)
        if(_name MATCHES "\\.mp4$") # the expected animation: the video test reads it in place
            continue()
        endif()
        add_custom_command(OUTPUT "${_stage}/${_dir}/${_name}"
            COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_file}" "${_stage}/${_dir}/${_name}"
            DEPENDS "${_file}"
            COMMENT "Staging conformance ${_dir}/${_name}" VERBATIM)
        list(APPEND _outputs "${_stage}/${_dir}/${_name}")
    endforeach()
endforeach()

# The model files (MANIFEST.md, "Model files referenced and the generator command for each").
set(_teapot "${ORRERY_CONFORMANCE_DIR}/patches/teapot.patch")
# One entry per model: file name and generator arguments, separated by '|'.
set(_models
    "plane_2_3.3d|plane|2|3"
    "box_2_3.3d|box|2|3"
    "sphere_1_10_10.3d|sphere|1|10|10"
    "sphere_1_8_8.3d|sphere|1|8|8"
    "cone_1_2_4_3.3d|cone|1|2|4|3"
    "bezier_10.3d|patch|${_teapot}|10"
    # 4_7.png's finer meshes (MANIFEST.md: the 2021/22 test_4_7.xml's cone and sphere).
    "cone_1_2_10_10.3d|cone|1|2|10|10"
    "sphere_1_32_32.3d|sphere|1|32|32")
file(MAKE_DIRECTORY "${_stage}/models")
foreach(_entry IN LISTS _models)
    string(REPLACE "|" ";" _parts "${_entry}")
    list(GET _parts 0 _name)
    list(SUBLIST _parts 1 -1 _args)
    set(_depends generator)
    if(_name STREQUAL "bezier_10.3d")
        list(APPEND _depends "${_teapot}")
    endif()
    add_custom_command(OUTPUT "${_stage}/models/${_name}"
        COMMAND generator ${_args} "${_stage}/models/${_name}"
        DEPENDS ${_depends}
        COMMENT "Generating conformance model ${_name}" VERBATIM)
    foreach(_dir IN ITEMS phase1 phase2 phase3 phase4)
        add_custom_command(OUTPUT "${_stage}/${_dir}/${_name}"
            COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_stage}/models/${_name}"
                    "${_stage}/${_dir}/${_name}"
            DEPENDS "${_stage}/models/${_name}" VERBATIM)
        list(APPEND _outputs "${_stage}/${_dir}/${_name}")
    endforeach()
endforeach()

# test_4_7.xml: 4_7.png has no XML in this set. MANIFEST.md: the same scene as test_4_6 with
# finer meshes, whose 2021/22 XML used `cone 1 2 10 10` and `sphere 1 32 32`, in an 800x800
# window. Ours is test_4_6.xml with those two models and that window (the camera, lights,
# transforms and textures as in 4_6: the screenshot shows the same view).
set(_xml_46 "${ORRERY_CONFORMANCE_DIR}/phase4/test_4_6.xml")
if(EXISTS "${_xml_46}")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_xml_46}")
    file(READ "${_xml_46}" _xml)
    string(REPLACE "cone_1_2_4_3.3d" "cone_1_2_10_10.3d" _xml "${_xml}")
    string(REPLACE "cone 1 2 4 3" "cone 1 2 10 10" _xml "${_xml}")
    string(REPLACE "sphere_1_8_8.3d" "sphere_1_32_32.3d" _xml "${_xml}")
    string(REPLACE "sphere 1 8 8" "sphere 1 32 32" _xml "${_xml}")
    string(REPLACE "width=\"512\" height=\"512\"" "width=\"800\" height=\"800\"" _xml "${_xml}")
    file(WRITE "${_stage}/phase4/test_4_7.xml" "${_xml}")
endif()

# phase4-course/: phase 4 for the course look, whose conformance needs the course's own texture
# coordinates (docs/CONFORMANCE.md, note (e)): the same files, but plane_2_3.3d and bezier_10.3d
# made with `--uv course` (the 2022/23-2024/25 generator of 4_6.png) and test_4_7.xml (the
# 2021/22 set's 4_7.png) naming plane_2_3_course2021.3d, made with `--uv course-2021`.
set(_course "${_stage}/phase4-course")
file(GLOB _files LIST_DIRECTORIES false "${ORRERY_CONFORMANCE_DIR}/phase4/*")
foreach(_file IN LISTS _files)
    get_filename_component(_name "${_file}" NAME)
    add_custom_command(OUTPUT "${_course}/${_name}"
        COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_file}" "${_course}/${_name}"
        DEPENDS "${_file}" VERBATIM)
    list(APPEND _outputs "${_course}/${_name}")
endforeach()
foreach(_name IN ITEMS box_2_3.3d sphere_1_8_8.3d cone_1_2_4_3.3d cone_1_2_10_10.3d
                       sphere_1_32_32.3d)
    add_custom_command(OUTPUT "${_course}/${_name}"
        COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_stage}/models/${_name}"
                "${_course}/${_name}"
        DEPENDS "${_stage}/models/${_name}" VERBATIM)
    list(APPEND _outputs "${_course}/${_name}")
endforeach()
foreach(_entry IN ITEMS "plane_2_3.3d|plane|2|3|--uv|course"
                        "plane_2_3_course2021.3d|plane|2|3|--uv|course-2021"
                        "bezier_10.3d|patch|${_teapot}|10|--uv|course")
    string(REPLACE "|" ";" _parts "${_entry}")
    list(GET _parts 0 _name)
    list(SUBLIST _parts 1 -1 _args)
    add_custom_command(OUTPUT "${_course}/${_name}"
        COMMAND generator ${_args} "${_course}/${_name}"
        DEPENDS generator "${_teapot}"
        COMMENT "Generating conformance model phase4-course/${_name}" VERBATIM)
    list(APPEND _outputs "${_course}/${_name}")
endforeach()
if(EXISTS "${_stage}/phase4/test_4_7.xml")
    file(READ "${_stage}/phase4/test_4_7.xml" _xml)
    string(REPLACE "plane_2_3.3d" "plane_2_3_course2021.3d" _xml "${_xml}")
    file(MAKE_DIRECTORY "${_course}")
    file(WRITE "${_course}/test_4_7.xml" "${_xml}")
endif()

add_custom_target(orrery_conformance_data ALL DEPENDS ${_outputs})
set(ORRERY_STAGED_CONFORMANCE_DIR "${_stage}" CACHE INTERNAL
    "Staged conformance scenes with their models")
message(STATUS "Conformance data: staged into ${_stage}")
