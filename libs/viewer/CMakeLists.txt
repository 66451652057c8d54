# orrery::viewer: the interactive window. A GLFW window with an OpenGL 4.5 core context, a
# stage::Stage drawing the scene, the fly/orbit cameras driven by keys and mouse, F5 reload and the
# Dear ImGui debug menu. Depends on stage, GLFW, Dear ImGui (Debian's libimgui.a, which holds the
# GLFW and OpenGL 3 backends; the latter loads libGL with dlopen) and fmt.
find_package(fmt CONFIG REQUIRED)
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

orrery_add_library(viewer SOURCES
    src/menu.cpp
    src/viewer.cpp
    src/window.cpp)
target_link_libraries(orrery_viewer
    PUBLIC orrery::stage
    PRIVATE orrery::glad glfw PkgConfig::IMGUI fmt::fmt ${CMAKE_DL_LIBS})
