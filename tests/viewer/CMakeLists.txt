# The viewer library: F5's reload logic (label cpu) and the window itself, in-process under an X
# server of the test's own (label window; Debian's xvfb): the menu, a resize, the same frame as the
# offscreen path.
orrery_add_test(viewer_tests
    SOURCES test_reloadable.cpp test_reload_scene.cpp
    LIBS orrery::viewer
    LABELS cpu)
target_compile_definitions(viewer_tests PRIVATE ORRERY_WINDOW_SCENE="${ORRERY_WINDOW_SCENE}")
if(TARGET orrery_window_scene)
    add_dependencies(viewer_tests orrery_window_scene)
endif()
if(ORRERY_BUILD_GL_TESTS)
    orrery_add_test(viewer_window_tests
        SOURCES test_viewer.cpp
        LIBS orrery::viewer
        LABELS window)
    target_compile_definitions(viewer_window_tests PRIVATE
        ORRERY_WINDOW_SCENE="${ORRERY_WINDOW_SCENE}")
    if(TARGET orrery_window_scene)
        add_dependencies(viewer_window_tests orrery_window_scene)
    endif()
endif()
