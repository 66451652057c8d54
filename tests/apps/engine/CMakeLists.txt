# The engine program end to end (the real binary, its exit status, stdout and stderr):
#   engine_tests              --check, --inspect, the command line, the hostile-input table of
#                             issue 12 (label cpu)
#   engine_gl_tests           --headless with the post-processing flags; conformance with the
#                             course's screenshots (label gl; skip without the course's data);
#                             --first-frame shards; --gl egl and osmesa give the same pixels
#   engine_window_tests       the window program around libs/viewer (label window)
set(_engine_defs
    ORRERY_PROGRAM_ENGINE="$<TARGET_FILE:engine>"
    ORRERY_STAGED_CONFORMANCE_DIR="${ORRERY_STAGED_CONFORMANCE_DIR}"
    ORRERY_WINDOW_SCENE="${ORRERY_WINDOW_SCENE}")
set(_engine_deps engine)
foreach(_needed IN ITEMS orrery_conformance_data orrery_window_scene)
    if(TARGET ${_needed})
        list(APPEND _engine_deps ${_needed})
    endif()
endforeach()

orrery_add_test(engine_tests
    SOURCES test_cli.cpp test_hostile.cpp
    LIBS orrery::geometry
    LABELS cpu)
target_compile_definitions(engine_tests PRIVATE ${_engine_defs})
add_dependencies(engine_tests ${_engine_deps})

# The demo as the build assembles it (scenes/CMakeLists.txt) passes the engine's own check.
if(TARGET demo-scene)
    foreach(_demo IN ITEMS solar_system solar_system_procedural)
        add_test(NAME "engine: demo ${_demo}.xml passes --check"
            COMMAND engine "${ORRERY_DEMO_DIR}/${_demo}.xml" --check)
        set_tests_properties("engine: demo ${_demo}.xml passes --check" PROPERTIES LABELS cpu)
    endforeach()
endif()

# The video test decodes the course's test_3_1.mp4 with ffmpeg (a test dependency only); it
# skips, saying so, without it.
find_program(ORRERY_FFMPEG ffmpeg DOC "ffmpeg, to decode the course's video (tests only)")
if(NOT ORRERY_FFMPEG)
    set(ORRERY_FFMPEG "")
endif()

if(ORRERY_BUILD_GL_TESTS)
    orrery_add_test(engine_gl_tests
        SOURCES test_postfx_flags.cpp test_conformance.cpp test_shards.cpp test_gl_backends.cpp
            test_video.cpp test_hostile_gl.cpp
            test_stats.cpp test_pick.cpp test_course_video.cpp test_warnings.cpp
        LIBS orrery::render orrery::stage
        LABELS gl)
    target_compile_definitions(engine_gl_tests PRIVATE ${_engine_defs}
        # The frame time of the test_3_1 screenshot is unknown: docs/CONFORMANCE.md, "test_3_1".
        ORRERY_TEST_3_1_TIME="26.85"
        # The scene time at the first frame of test_3_1.mp4: docs/CONFORMANCE.md, "The video".
        ORRERY_VIDEO_OFFSET=22.367
        ORRERY_FFMPEG="${ORRERY_FFMPEG}")
    add_dependencies(engine_gl_tests ${_engine_deps})
    if(TARGET orrery-glinfo)
        target_compile_definitions(engine_gl_tests PRIVATE
            ORRERY_PROGRAM_GLINFO="$<TARGET_FILE:orrery-glinfo>")
        add_dependencies(engine_gl_tests orrery-glinfo)
    endif()

    orrery_add_test(engine_window_tests
        SOURCES test_window.cpp
        LIBS orrery::render
        LABELS window)
    target_compile_definitions(engine_window_tests PRIVATE ${_engine_defs})
    add_dependencies(engine_window_tests ${_engine_deps})
endif()
