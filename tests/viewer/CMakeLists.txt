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
    # The picking test sends X events to the GLFW window itself (GLFW's native X11 access).
    find_package(glfw3 REQUIRED)
    find_package(X11 REQUIRED)
    orrery_add_test(viewer_window_tests
        SOURCES test_viewer.cpp test_pick_window.cpp
        LIBS orrery::viewer glfw X11::X11
        LABELS window)
    target_compile_definitions(viewer_window_tests PRIVATE
        ORRERY_WINDOW_SCENE="${ORRERY_WINDOW_SCENE}")
    if(TARGET orrery_window_scene)
        add_dependencies(viewer_window_tests orrery_window_scene)
    endif()
endif()
