# Tests of the programs' own logic (label cpu): cameras and reload (apps/engine), the demo's
# generated assets (apps/demo-assets). The window tests (label window) run the engine under their
# own Xvfb; the demo's golden image (label gl) renders it under OSMesa.
set(_app_sources main.cpp)
set(_app_libs "")
if(TARGET orrery_engine_interactive)
    list(APPEND _app_sources test_camera.cpp test_reloadable.cpp)
    list(APPEND _app_libs orrery_engine_interactive)
endif()
if(TARGET orrery_demo_assets)
    list(APPEND _app_sources test_demo_assets.cpp)
    list(APPEND _app_libs orrery_demo_assets)
endif()

# The window test's scene: data/window_test.xml next to a generated sphere, in the build tree.
set(_window_scene_dir "${CMAKE_CURRENT_BINARY_DIR}/window-scene")
set(_window_scene "${_window_scene_dir}/window_test.xml")
if(TARGET generator AND TARGET orrery_engine_bridge)
    add_custom_command(OUTPUT "${_window_scene_dir}/sphere.3d"
        COMMAND ${CMAKE_COMMAND} -E make_directory "${_window_scene_dir}"
        COMMAND generator sphere 1 32 16 "${_window_scene_dir}/sphere.3d"
        DEPENDS generator VERBATIM)
    add_custom_command(OUTPUT "${_window_scene}"
        COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/data/window_test.xml"
                "${_window_scene}"
        DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/window_test.xml" VERBATIM)
    add_custom_target(app_window_scene ALL DEPENDS "${_window_scene_dir}/sphere.3d"
                                                   "${_window_scene}")
    list(APPEND _app_sources test_reload_scene.cpp)
    list(APPEND _app_libs orrery_engine_bridge)
endif()

if(_app_libs)
    orrery_add_test(app_tests SOURCES ${_app_sources} LIBS ${_app_libs} LABELS cpu)
    target_compile_definitions(app_tests PRIVATE ORRERY_WINDOW_SCENE="${_window_scene}")
    if(TARGET app_window_scene)
        add_dependencies(app_tests app_window_scene)
    endif()
endif()

if(TARGET engine AND TARGET app_window_scene AND ORRERY_BUILD_GL_TESTS)
    orrery_add_test(app_window_tests SOURCES main.cpp test_window.cpp
        LIBS orrery_engine_bridge LABELS window)
    target_compile_definitions(app_window_tests PRIVATE
        ORRERY_ENGINE_EXE="$<TARGET_FILE:engine>" ORRERY_WINDOW_SCENE="${_window_scene}")
    add_dependencies(app_window_tests engine app_window_scene)
endif()

# The demo as the build assembles it (scenes/CMakeLists.txt) passes the engine's own check.
if(TARGET engine AND TARGET demo-scene)
    foreach(_demo IN ITEMS solar_system solar_system_procedural)
        add_test(NAME "app: demo ${_demo}.xml passes --check"
            COMMAND engine "${ORRERY_DEMO_DIR}/${_demo}.xml" --check)
        set_tests_properties("app: demo ${_demo}.xml passes --check" PROPERTIES LABELS cpu)
    endforeach()
endif()

# The demo's golden image, rendered offscreen under OSMesa (test_demo_golden.cpp says how to
# re-bless it).
if(TARGET demo-scene AND TARGET orrery_engine_bridge AND ORRERY_BUILD_GL_TESTS)
    orrery_add_test(app_gl_tests SOURCES main.cpp test_demo_golden.cpp
        LIBS orrery_engine_bridge LABELS gl)
    target_compile_definitions(app_gl_tests PRIVATE ORRERY_DEMO_DIR="${ORRERY_DEMO_DIR}")
    add_dependencies(app_gl_tests demo-scene)
endif()
