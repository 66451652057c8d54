# Command-line tests of the programs in apps/: each folder is added when its program is built.
if(TARGET generator)
    add_subdirectory(generator)
endif()
if(TARGET engine)
    add_subdirectory(engine)
endif()

# Every program prints `<program> (Orrery) <project version>` for --version (help2man's format).
string(REPLACE "." "\\." _version_regex "${PROJECT_VERSION}")
foreach(_program IN ITEMS generator engine orrery-glinfo)
    if(TARGET ${_program})
        add_test(NAME "${_program}: --version" COMMAND ${_program} --version)
        set_tests_properties("${_program}: --version" PROPERTIES LABELS "cpu;apps"
            PASS_REGULAR_EXPRESSION "^${_program} \\(Orrery\\) ${_version_regex}\n$")
    endif()
endforeach()

if(TARGET orrery-compare)
    add_subdirectory(compare)
endif()
