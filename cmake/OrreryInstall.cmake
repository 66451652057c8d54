# `cmake --install` and the package config: the libraries a C++ project can use with
#   find_package(orrery 0.2 REQUIRED COMPONENTS geometry scene render postfx stage)
# (each component brings the ones it depends on, and find_dependency looks up only the packages
# those components need: geometry alone needs GLM and tinygltf), their public headers, the programs and
# their man pages. docs/install.md is the user's side of this file; cmake/OrreryPackage.cmake
# makes the .deb from the same rules.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ORRERY_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/orrery" CACHE STRING
    "Where orreryConfig.cmake is installed, relative to the prefix")
# viewer (the window) and demo (the demo's content) are the engine's own, not installed.
set(_orrery_installable geometry scene render postfx stage)

# What each component needs found before its targets load, as CMake code for the config file.
set(_orrery_find_geometry "find_dependency(glm)\n    find_dependency(TinyGLTF)")
set(_orrery_find_scene "find_dependency(glm)\n    find_dependency(fmt CONFIG)")
if(ORRERY_TINYXML2_TARGET STREQUAL "tinyxml2::tinyxml2")
    string(APPEND _orrery_find_scene "\n    find_dependency(tinyxml2 CONFIG)")
else()
    string(APPEND _orrery_find_scene "\n    find_dependency(PkgConfig)\n"
           "    pkg_check_modules(TINYXML2 REQUIRED QUIET IMPORTED_TARGET tinyxml2)")
endif()
# Debian's stb is a library (libstb.so), not headers only.
string(CONCAT _orrery_find_render "find_dependency(glm)\n    find_dependency(fmt CONFIG)\n"
    "    find_dependency(meshoptimizer CONFIG)\n"
    "    find_dependency(PkgConfig)\n    pkg_check_modules(STB REQUIRED QUIET IMPORTED_TARGET stb)")
if(ORRERY_HAVE_EGL)
    string(APPEND _orrery_find_render "\n    pkg_check_modules(EGL REQUIRED QUIET IMPORTED_TARGET egl)")
endif()
if(ORRERY_HAVE_OSMESA)
    string(APPEND _orrery_find_render
           "\n    pkg_check_modules(OSMESA REQUIRED QUIET IMPORTED_TARGET osmesa)")
endif()
set(_orrery_find_postfx "find_dependency(fmt CONFIG)")
string(CONCAT _orrery_find_stage "find_dependency(fmt CONFIG)\n    find_dependency(Threads)\n"
    "    find_dependency(PkgConfig)\n"
    "    pkg_check_modules(STB REQUIRED QUIET IMPORTED_TARGET stb)\n"
    "    pkg_check_modules(SPNG REQUIRED QUIET IMPORTED_TARGET spng)")

set(ORRERY_INSTALLED_LIBS "")
set(ORRERY_CONFIG_COMPONENTS "")
foreach(lib IN LISTS _orrery_installable)
    if(NOT lib IN_LIST ORRERY_ENABLED_LIBS)
        continue()
    endif()
    list(APPEND ORRERY_INSTALLED_LIBS ${lib})
    set(_targets orrery_${lib})
    if(lib STREQUAL "render")
        list(APPEND _targets orrery_glad)
        install(DIRECTORY "${CMAKE_BINARY_DIR}/glad/include/"
                DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/orrery/glad")
    endif()
    install(TARGETS ${_targets} EXPORT orrery-${lib}-targets
            ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
    install(DIRECTORY "${CMAKE_SOURCE_DIR}/libs/${lib}/include/"
            DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
    install(EXPORT orrery-${lib}-targets NAMESPACE orrery::
            DESTINATION "${ORRERY_INSTALL_CMAKEDIR}")
    string(APPEND ORRERY_CONFIG_COMPONENTS
           "set(_orrery_deps_${lib} \"${_orrery_deps_${lib}}\")\n"
           "macro(_orrery_find_${lib})\n    ${_orrery_find_${lib}}\nendmacro()\n")
endforeach()

if(ORRERY_INSTALLED_LIBS)
    configure_package_config_file("${CMAKE_SOURCE_DIR}/cmake/orreryConfig.cmake.in"
        "${CMAKE_BINARY_DIR}/orreryConfig.cmake"
        INSTALL_DESTINATION "${ORRERY_INSTALL_CMAKEDIR}")
    # 0.x: a minor version may break the interface, so 0.2 accepts 0.2.* only.
    write_basic_package_version_file("${CMAKE_BINARY_DIR}/orreryConfigVersion.cmake"
        VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
    install(FILES "${CMAKE_BINARY_DIR}/orreryConfig.cmake"
                  "${CMAKE_BINARY_DIR}/orreryConfigVersion.cmake"
            DESTINATION "${ORRERY_INSTALL_CMAKEDIR}")
endif()

# The programs, and their man pages made from --help and --version by Debian's help2man.
find_program(ORRERY_HELP2MAN help2man DOC "help2man: man pages from --help (Debian: help2man)")
find_program(ORRERY_GZIP gzip)
set(_orrery_man_pages "")
set(_orrery_man_name_generator "tessellate primitives and Bezier patches into model files")
set(_orrery_man_name_engine "show, check or render headless an XML scene")
set(_orrery_man_name_orrery-glinfo "list the headless OpenGL backends and render a test pattern")
set(_orrery_man_name_orrery-compare "compare a rendered picture with a reference screenshot")
foreach(program IN ITEMS generator engine orrery-glinfo orrery-compare)
    if(NOT TARGET ${program})
        continue()
    endif()
    install(TARGETS ${program} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
    if(ORRERY_HELP2MAN AND ORRERY_GZIP)
        set(_page "${CMAKE_BINARY_DIR}/man/${program}.1.gz")
        add_custom_command(OUTPUT "${_page}"
            COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${ORRERY_HELP2MAN} -DGZIP=${ORRERY_GZIP}
                    -DPROGRAM=$<TARGET_FILE:${program}> -DOUTPUT=${_page}
                    "-DNAME=${_orrery_man_name_${program}}"
                    -P "${CMAKE_SOURCE_DIR}/cmake/OrreryManPage.cmake"
            DEPENDS ${program} "${CMAKE_SOURCE_DIR}/cmake/OrreryManPage.cmake"
            COMMENT "help2man: ${program}.1" VERBATIM)
        list(APPEND _orrery_man_pages "${_page}")
    endif()
endforeach()
if(_orrery_man_pages)
    add_custom_target(orrery_man_pages ALL DEPENDS ${_orrery_man_pages})
    install(FILES ${_orrery_man_pages} DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
elseif(TARGET engine OR TARGET generator)
    message(STATUS "help2man or gzip not found: no man pages (Debian: help2man)")
endif()
