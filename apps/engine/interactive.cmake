# The engine's window mode, and its parts that tests use without a window. Included from
# apps/CMakeLists.txt (after apps/engine/CMakeLists.txt has made the `engine` target).
#   orrery_engine_interactive  cameras (camera.cpp): GLM only, tested in tests/app
#   orrery_engine_bridge       scene -> renderer (scene_bridge.cpp): shared by the window mode,
#                              the demo's golden-image test and benchmarks
#   engine += window_mode.cpp gl_window.cpp debug_menu.cpp (GLFW, Dear ImGui) when render is built
add_library(orrery_engine_interactive STATIC ${CMAKE_CURRENT_LIST_DIR}/camera.cpp)
target_include_directories(orrery_engine_interactive PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(orrery_engine_interactive PUBLIC orrery::geometry glm::glm
                                                PRIVATE orrery::warnings)

if(NOT TARGET orrery::scene OR NOT TARGET orrery::render)
    return()
endif()

add_library(orrery_engine_bridge STATIC ${CMAKE_CURRENT_LIST_DIR}/scene_bridge.cpp)
target_include_directories(orrery_engine_bridge PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(orrery_engine_bridge PUBLIC orrery::scene orrery::render
                                           PRIVATE orrery::warnings)
# With postfx the window and the offscreen pictures go through its HDR pipeline (bloom, tone
# mapping); without it through the renderer's plain sRGB resolve.
if(TARGET orrery::postfx)
    target_link_libraries(orrery_engine_bridge PUBLIC orrery::postfx)
    target_compile_definitions(orrery_engine_bridge PUBLIC ORRERY_ENGINE_POSTFX=1)
else()
    target_compile_definitions(orrery_engine_bridge PUBLIC ORRERY_ENGINE_POSTFX=0)
endif()

if(TARGET engine)
    find_package(glfw3 REQUIRED)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
    target_sources(engine PRIVATE
        ${CMAKE_CURRENT_LIST_DIR}/window_mode.cpp
        ${CMAKE_CURRENT_LIST_DIR}/gl_window.cpp
        ${CMAKE_CURRENT_LIST_DIR}/debug_menu.cpp)
    # Debian's libimgui.a holds the GLFW and OpenGL 3 backends; the latter loads libGL with dlopen.
    target_link_libraries(engine PRIVATE orrery_engine_interactive orrery_engine_bridge glfw
                                         PkgConfig::IMGUI ${CMAKE_DL_LIBS})
    target_compile_definitions(engine PRIVATE ORRERY_ENGINE_WINDOW=1)
endif()
