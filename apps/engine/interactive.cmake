# The window mode's pure parts (cameras), a library so that tests/app can test them without a
# window. Included from apps/engine/CMakeLists.txt.
add_library(orrery_engine_interactive STATIC ${CMAKE_CURRENT_LIST_DIR}/camera.cpp)
target_include_directories(orrery_engine_interactive PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(orrery_engine_interactive PUBLIC orrery::geometry glm::glm
                                                PRIVATE orrery::warnings)

# The window mode, compiled into the engine when the renderer is built.
if(TARGET engine AND TARGET orrery::render)
    find_package(glfw3 REQUIRED)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
    target_sources(engine PRIVATE
        ${CMAKE_CURRENT_LIST_DIR}/window_mode.cpp
        ${CMAKE_CURRENT_LIST_DIR}/gl_window.cpp
        ${CMAKE_CURRENT_LIST_DIR}/debug_menu.cpp
        ${CMAKE_CURRENT_LIST_DIR}/scene_bridge.cpp)
    target_link_libraries(engine PRIVATE orrery_engine_interactive orrery::render glfw
                                         PkgConfig::IMGUI ${CMAKE_DL_LIBS})
    target_compile_definitions(engine PRIVATE ORRERY_ENGINE_WINDOW=1)
endif()
