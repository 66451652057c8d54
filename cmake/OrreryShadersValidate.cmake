# Script mode (cmake -P), run as a ctest: validates FILE with glslangValidator, plain and once per
# entry of VARIANTS (defines joined by '+', e.g. "EXPLODE+UNLIT").
# A file without `main(` is a library of functions linked into programs next to another shader of
# its stage (render's shadows.frag, postfx's bright_weight.frag): it is validated plain only, since
# the variant runs link and a library has no entry point. Every other file of its stage and folder
# is linked with a library in the variant runs that define the library's name in capitals
# (shadows.frag with SHADOWS), as the renderer links it, and in every variant run when the file
# names the library on a `// links: NAME.frag ...` line (postfx's fullscreen_program() links those
# always), so the functions it declares resolve.
file(READ "${FILE}" text)
string(FIND "${text}" "main(" has_main)
get_filename_component(dir "${FILE}" DIRECTORY)
get_filename_component(ext "${FILE}" LAST_EXT)
set(libraries "")
file(GLOB siblings "${dir}/*${ext}")
foreach(sibling IN LISTS siblings)
    if(NOT sibling STREQUAL FILE)
        file(READ "${sibling}" sibling_text)
        string(FIND "${sibling_text}" "main(" sibling_main)
        if(sibling_main EQUAL -1)
            list(APPEND libraries "${sibling}")
        endif()
    endif()
endforeach()

# The libraries the file links always: its `// links:` lines.
set(always "")
string(REGEX MATCHALL "// links:[^\n]*" link_lines "${text}")
foreach(link_line IN LISTS link_lines)
    string(REGEX REPLACE "^// links:" "" names_text "${link_line}")
    string(REGEX MATCHALL "[^ ]+" named_files "${names_text}")
    foreach(named IN LISTS named_files)
        if(NOT EXISTS "${dir}/${named}")
            message(FATAL_ERROR "${FILE} links ${named}, which is not in ${dir}")
        endif()
        list(APPEND always "${dir}/${named}")
    endforeach()
endforeach()

set(runs "<plain>")
if(NOT has_main EQUAL -1)
    list(APPEND runs ${VARIANTS})
endif()
foreach(variant IN LISTS runs)
    set(defines "")
    set(linked "")
    if(NOT variant STREQUAL "<plain>")
        string(REPLACE "+" ";" names "${variant}")
        foreach(name IN LISTS names)
            list(APPEND defines "-D${name}")
        endforeach()
        foreach(library IN LISTS libraries)
            get_filename_component(stem "${library}" NAME_WE)
            string(TOUPPER "${stem}" define)
            list(FIND names "${define}" named)
            list(FIND always "${library}" linked_always)
            if(NOT named EQUAL -1 OR NOT linked_always EQUAL -1)
                list(APPEND linked "${library}")
            endif()
        endforeach()
    endif()
    if(defines)
        list(PREPEND defines "-l") # glslangValidator takes -D only when linking
    endif()
    execute_process(COMMAND "${VALIDATOR}" ${defines} "${FILE}" ${linked}
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "glslangValidator rejects ${FILE} (${variant}):\n${out}${err}")
    endif()
    message(STATUS "${FILE} (${variant}): ok")
endforeach()
