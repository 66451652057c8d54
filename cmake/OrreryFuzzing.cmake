# libFuzzer targets (the `fuzz` preset: clang-14, -fsanitize=fuzzer-no-link,address,undefined for
# every compiled file, -fsanitize=fuzzer added for the targets). scripts/fuzz.sh builds them and
# runs each for a while; tests/fuzz/ holds the targets, their seeds and dictionaries.

option(ORRERY_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs clang; see the fuzz preset)" OFF)

set(ORRERY_FUZZ_MANIFEST "${CMAKE_BINARY_DIR}/fuzzers.tsv")
set_property(GLOBAL PROPERTY ORRERY_FUZZERS "")

# orrery_add_fuzzer(NAME SOURCES ... LIBS ... SEEDS DIR... [PATTERN GLOB] [DICT FILE])
# One libFuzzer executable fuzz_<NAME> in ${CMAKE_BINARY_DIR}/fuzz/, listed in the manifest that
# scripts/fuzz.sh reads: it runs the target with the files of each SEEDS folder that match PATTERN
# (default *) as seeds, and DICT as its dictionary. A ctest entry (label fuzz) replays the seeds
# once, so a target that crashes on its own seeds fails `ctest --preset fuzz`.
function(orrery_add_fuzzer name)
    cmake_parse_arguments(ARG "" "PATTERN;DICT" "SOURCES;LIBS;SEEDS" ${ARGN})
    if(NOT ARG_PATTERN)
        set(ARG_PATTERN "*")
    endif()
    set(target fuzz_${name})
    add_executable(${target} ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_LIBS} orrery::warnings)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
    set(dict "-")
    if(ARG_DICT)
        set(dict "${ARG_DICT}")
    endif()
    list(JOIN ARG_SEEDS ";" seeds)
    set_property(GLOBAL APPEND_STRING PROPERTY ORRERY_FUZZERS
        "${name}\t$<TARGET_FILE:${target}>\t${dict}\t${ARG_PATTERN}\t${seeds}\n")
    # The replay uses the repository's seeds only (reference data elsewhere holds other files).
    set(replay "")
    foreach(dir IN LISTS ARG_SEEDS)
        if(IS_DIRECTORY "${dir}")
            file(REAL_PATH "${dir}" real)
            cmake_path(IS_PREFIX CMAKE_SOURCE_DIR "${real}" NORMALIZE inside)
            if(inside)
                list(APPEND replay "${real}")
            endif()
        endif()
    endforeach()
    add_test(NAME "${target}: replay seeds" COMMAND ${target} -runs=0 ${replay})
    set_tests_properties("${target}: replay seeds" PROPERTIES LABELS "fuzz")
endfunction()

# Writes the manifest: one tab-separated line per target (name, executable, dictionary or -,
# seed pattern, seed folders separated by ;).
function(orrery_write_fuzz_manifest)
    get_property(lines GLOBAL PROPERTY ORRERY_FUZZERS)
    file(GENERATE OUTPUT "${ORRERY_FUZZ_MANIFEST}" CONTENT "${lines}")
endfunction()
