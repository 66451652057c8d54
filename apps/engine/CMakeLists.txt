# engine: the scene engine program: argument parsing, mode selection and reporting around
# libs/stage (--check, --headless) and libs/viewer (the window); --inspect prints libs/scene's
# evaluated frame as JSON.
find_package(CLI11 CONFIG REQUIRED)

add_executable(engine
    main.cpp
    check_mode.cpp
    headless_mode.cpp
    inspect_mode.cpp
    pick_mode.cpp
    postfx_options.cpp
    window_mode.cpp)
target_link_libraries(engine PRIVATE orrery::viewer orrery::stage CLI11::CLI11 orrery::warnings)
target_compile_definitions(engine PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
