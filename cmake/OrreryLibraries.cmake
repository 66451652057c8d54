# Dependency closure of the requested libraries, and the helper each library uses to declare itself.

set(_orrery_deps_geometry "")
set(_orrery_deps_scene "geometry")
set(_orrery_deps_render "geometry")
set(_orrery_deps_postfx "render;geometry")
set(_orrery_deps_stage "postfx;render;scene;geometry")
set(_orrery_deps_viewer "stage;postfx;render;scene;geometry")
set(_orrery_deps_demo "render;geometry")
# The order subdirectories are added in: every library after its dependencies.
set(ORRERY_ALL_LIBS geometry scene render postfx stage viewer demo)

function(orrery_resolve_libraries requested out_var)
    set(result "")
    foreach(lib IN LISTS requested)
        if(NOT DEFINED _orrery_deps_${lib})
            message(FATAL_ERROR "ORRERY_LIBS: unknown library '${lib}' (known: ${ORRERY_ALL_LIBS})")
        endif()
        list(APPEND result ${lib} ${_orrery_deps_${lib}})
    endforeach()
    # Keep the canonical order so subdirectories are added after their dependencies.
    set(ordered "")
    foreach(lib IN LISTS ORRERY_ALL_LIBS)
        if(lib IN_LIST result)
            list(APPEND ordered ${lib})
        endif()
    endforeach()
    set(${out_var} "${ordered}" PARENT_SCOPE)
endfunction()

include(GNUInstallDirs)

# orrery_add_library(NAME SOURCES ...): static library orrery_<NAME>, alias orrery::<NAME>,
# public headers in libs/<NAME>/include, warnings on.
function(orrery_add_library name)
    cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
    add_library(orrery_${name} STATIC ${ARG_SOURCES})
    add_library(orrery::${name} ALIAS orrery_${name})
    target_include_directories(orrery_${name} PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_compile_features(orrery_${name} PUBLIC cxx_std_20)
    # Installed and exported as orrery::<NAME> (cmake/OrreryInstall.cmake); the warning flags are
    # the build's own business.
    set_target_properties(orrery_${name} PROPERTIES EXPORT_NAME ${name})
    target_link_libraries(orrery_${name} PRIVATE $<BUILD_INTERFACE:orrery::warnings>)
endfunction()

function(orrery_library_enabled name out_var)
    if(name IN_LIST ORRERY_ENABLED_LIBS)
        set(${out_var} TRUE PARENT_SCOPE)
    else()
        set(${out_var} FALSE PARENT_SCOPE)
    endif()
endfunction()
