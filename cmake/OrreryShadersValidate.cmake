# Script mode (cmake -P), run as a ctest: validates FILE with glslangValidator, plain and once per
# entry of VARIANTS (defines joined by '+', e.g. "EXPLODE+UNLIT").
set(runs "<plain>")
list(APPEND runs ${VARIANTS})
foreach(variant IN LISTS runs)
    set(defines "")
    if(NOT variant STREQUAL "<plain>")
        string(REPLACE "+" ";" names "${variant}")
        foreach(name IN LISTS names)
            list(APPEND defines "-D${name}")
        endforeach()
    endif()
    if(defines)
        list(PREPEND defines "-l") # glslangValidator takes -D only when linking
    endif()
    execute_process(COMMAND "${VALIDATOR}" ${defines} "${FILE}"
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "glslangValidator rejects ${FILE} (${variant}):\n${out}${err}")
    endif()
    message(STATUS "${FILE} (${variant}): ok")
endforeach()
