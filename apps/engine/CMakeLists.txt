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
