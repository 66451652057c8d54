# engine: the scene engine program. The non-GL modes (--check, --inspect) need only orrery::scene;
# the render modes are added by their own files when orrery::render is enabled.
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_executable(engine
    main.cpp
    check_mode.cpp
    inspect_mode.cpp)
target_link_libraries(engine PRIVATE orrery::scene CLI11::CLI11 PkgConfig::STB orrery::warnings)

# engine --headless: off-screen rendering to PNG (headless_mode.cpp), when render is built. It
# draws through orrery_engine_bridge (scene -> renderer), made in interactive.cmake.
if(TARGET orrery_render)
    target_sources(engine PRIVATE headless_mode.cpp)
    target_link_libraries(engine PRIVATE orrery::render orrery_engine_bridge)
    target_compile_definitions(engine PRIVATE ORRERY_ENGINE_HEADLESS)
    if(TARGET orrery::postfx) # --bloom, --exposure, --tonemap, ... (postfx_options.cpp)
        target_sources(engine PRIVATE postfx_options.cpp)
    endif()
endif()
