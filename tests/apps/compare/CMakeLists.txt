# orrery-compare end to end: its figures, exit status (0 / 1 below the thresholds / 2 on bad
# input), --find-client on a capture with a title bar, --diff and --json.
orrery_add_test(compare_tests
    SOURCES test_compare_cli.cpp
    LIBS orrery::render
    LABELS cpu)
target_compile_definitions(compare_tests PRIVATE
    ORRERY_PROGRAM_COMPARE="$<TARGET_FILE:orrery-compare>")
add_dependencies(compare_tests orrery-compare)
