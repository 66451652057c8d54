# Shader embedding shared by libs/render and libs/postfx.
#
# orrery_embed_shaders(TARGET tgt NAMESPACE ns FUNCTION fn LIBRARY_NAME name DIR dir FILES a.vert ...)
#   Generates, at build time, a .cpp that defines
#       const orrery::render::ShaderLibrary& ns::fn();
#   holding every file's text as a string literal (looked up by its file name, e.g. "mesh.vert"),
#   and adds it to `tgt`. Declare the function yourself in a private header. Editing a shader
#   regenerates the file. Each file must start with its `#version` line (Program inserts defines
#   and a `#line` directive after it).
#   orrery_add_shader_tests(tgt) (below, called from tests/) then adds, when glslangValidator is
#   installed, a ctest `shaders: <name>/<file>` (label cpu) per file that validates it for its
#   stage (.vert/.geom/.frag/.comp), plain and with each define set listed in VARIANTS
#   ("UNLIT;A=1+B" -> one run per entry, defines within an entry joined by '+').

find_program(ORRERY_GLSLANG_VALIDATOR glslangValidator DOC "Khronos GLSL validator (glslang-tools)")
# Cache entries, not plain variables: orrery_add_shader_tests() is called from tests/, a directory
# that does not inherit the variables of the one that included this file (with a plain variable
# its tests ran `cmake -P ""`, which validates nothing and passes).
set(_orrery_shaders_script "${CMAKE_CURRENT_LIST_DIR}/OrreryShadersEmbed.cmake" CACHE INTERNAL "")
set(_orrery_shaders_validate "${CMAKE_CURRENT_LIST_DIR}/OrreryShadersValidate.cmake"
    CACHE INTERNAL "")

function(orrery_embed_shaders)
    cmake_parse_arguments(ARG "" "TARGET;NAMESPACE;FUNCTION;LIBRARY_NAME;DIR" "FILES;VARIANTS" ${ARGN})
    foreach(required TARGET NAMESPACE FUNCTION DIR FILES)
        if(NOT ARG_${required})
            message(FATAL_ERROR "orrery_embed_shaders(): ${required} is required")
        endif()
    endforeach()
    if(NOT ARG_LIBRARY_NAME)
        set(ARG_LIBRARY_NAME "${ARG_TARGET}")
    endif()
    set(out "${CMAKE_CURRENT_BINARY_DIR}/generated/${ARG_TARGET}_${ARG_FUNCTION}.cpp")
    set(inputs "")
    foreach(file IN LISTS ARG_FILES)
        list(APPEND inputs "${ARG_DIR}/${file}")
    endforeach()
    add_custom_command(OUTPUT "${out}"
        COMMAND ${CMAKE_COMMAND} "-DOUT=${out}" "-DDIR=${ARG_DIR}" "-DFILES=${ARG_FILES}"
                "-DNAMESPACE=${ARG_NAMESPACE}" "-DFUNCTION=${ARG_FUNCTION}"
                "-DLIBRARY_NAME=${ARG_LIBRARY_NAME}" -P "${_orrery_shaders_script}"
        DEPENDS ${inputs} "${_orrery_shaders_script}"
        COMMENT "Embedding ${ARG_LIBRARY_NAME} shaders"
        VERBATIM)
    target_sources(${ARG_TARGET} PRIVATE "${out}")

    set(paths "")
    foreach(file IN LISTS ARG_FILES)
        list(APPEND paths "${ARG_DIR}/${file}")
    endforeach()
    set_property(TARGET ${ARG_TARGET} APPEND PROPERTY ORRERY_SHADER_FILES ${paths})
    set_property(TARGET ${ARG_TARGET} PROPERTY ORRERY_SHADER_VARIANTS "${ARG_VARIANTS}")
    set_property(TARGET ${ARG_TARGET} PROPERTY ORRERY_SHADER_LIBRARY "${ARG_LIBRARY_NAME}")
endfunction()

# orrery_add_shader_tests(tgt): one ctest per shader embedded into `tgt` (call it from tests/, where
# testing is enabled). Skipped with a message when glslangValidator is not installed.
function(orrery_add_shader_tests target)
    if(NOT ORRERY_GLSLANG_VALIDATOR)
        message(STATUS "glslangValidator not found: the shaders of ${target} are not validated")
        return()
    endif()
    get_target_property(files ${target} ORRERY_SHADER_FILES)
    get_target_property(variants ${target} ORRERY_SHADER_VARIANTS)
    get_target_property(library ${target} ORRERY_SHADER_LIBRARY)
    foreach(path IN LISTS files)
        get_filename_component(file "${path}" NAME)
        add_test(NAME "shaders: ${library}/${file}"
            COMMAND ${CMAKE_COMMAND} "-DVALIDATOR=${ORRERY_GLSLANG_VALIDATOR}" "-DFILE=${path}"
                    "-DVARIANTS=${variants}" -P "${_orrery_shaders_validate}")
        set_tests_properties("shaders: ${library}/${file}" PROPERTIES LABELS cpu)
    endforeach()
endfunction()
