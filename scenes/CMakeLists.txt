# The demo scene, assembled into build/<preset>/scenes/ at build time (target demo-scene, part of
# ALL): the generator writes its models, orrery-demo-assets its textures and its XML (the committed
# scenes/solar_system.xml with the asteroid belt spliced in). Nothing here is committed output.
#
#   solar_system.xml             the demo; textures NAME.png are Stellarium's planet maps when the
#                                optional package stellarium-data is installed (ORRERY_STELLARIUM_
#                                TEXTURES, looked up at configure time), procedural ones otherwise
#   solar_system_procedural.xml  the same scene with the procedural textures only, whatever is
#                                installed: what the golden-image test and the benchmarks render
if(NOT TARGET generator OR NOT TARGET orrery-demo-assets)
    message(STATUS "scenes: the demo needs the generator and orrery-demo-assets; skipped")
    return()
endif()

set(ORRERY_STELLARIUM_TEXTURES "/usr/share/stellarium/textures" CACHE PATH
    "Stellarium's planet maps (Debian: stellarium-data, optional); used by the demo when present")
set(ORRERY_DEMO_ROCKS 5000 CACHE STRING "Number of asteroids in the demo's belt")

set(_out "${CMAKE_CURRENT_BINARY_DIR}")
set(_outputs "")

# orrery_demo_model(FILE generator arguments...): build/<preset>/scenes/FILE from the generator.
function(orrery_demo_model file)
    set(_inputs "")
    foreach(_arg IN LISTS ARGN)
        if(IS_ABSOLUTE "${_arg}" AND EXISTS "${_arg}")
            list(APPEND _inputs "${_arg}") # e.g. the .patch file: regenerate when it changes
        endif()
    endforeach()
    add_custom_command(OUTPUT "${_out}/${file}"
        COMMAND generator ${ARGN} "${_out}/${file}"
        DEPENDS generator ${_inputs}
        COMMENT "generator ${ARGN} ${file}"
        VERBATIM)
    set(_outputs ${_outputs} "${_out}/${file}" PARENT_SCOPE)
endfunction()

orrery_demo_model(sphere.3d sphere 1 48 24)
orrery_demo_model(asteroid.3d sphere 1 6 4)
orrery_demo_model(ring.3d torus 1.25 2.3 96 8)
# The comet is the Utah teapot, from the repository's own copy of Newell's public-domain patches
# (data/teapot.patch, see data/README.md), so every clone has it.
orrery_demo_model(comet.3d patch "${PROJECT_SOURCE_DIR}/data/teapot.patch" 8)

# Textures: NAME.png (best available) and NAME-procedural.png for every planet, moon and rock.
set(_stellarium_args "")
if(IS_DIRECTORY "${ORRERY_STELLARIUM_TEXTURES}")
    set(_stellarium_args --stellarium "${ORRERY_STELLARIUM_TEXTURES}")
    message(STATUS "scenes: demo textures from ${ORRERY_STELLARIUM_TEXTURES}")
else()
    message(STATUS "scenes: no Stellarium maps (optional package stellarium-data); the demo uses "
                   "procedural textures")
endif()
add_custom_command(OUTPUT "${_out}/textures.stamp"
    COMMAND orrery-demo-assets textures "${_out}" ${_stellarium_args}
    COMMAND ${CMAKE_COMMAND} -E touch "${_out}/textures.stamp"
    DEPENDS orrery-demo-assets
    COMMENT "demo textures"
    VERBATIM)
list(APPEND _outputs "${_out}/textures.stamp")

set(_template "${CMAKE_CURRENT_SOURCE_DIR}/solar_system.xml")
add_custom_command(OUTPUT "${_out}/solar_system.xml"
    COMMAND orrery-demo-assets scene "${_template}" "${_out}/solar_system.xml"
            --rocks ${ORRERY_DEMO_ROCKS}
    DEPENDS orrery-demo-assets "${_template}"
    COMMENT "demo scene solar_system.xml (${ORRERY_DEMO_ROCKS} asteroids)"
    VERBATIM)
add_custom_command(OUTPUT "${_out}/solar_system_procedural.xml"
    COMMAND orrery-demo-assets scene "${_template}" "${_out}/solar_system_procedural.xml"
            --rocks ${ORRERY_DEMO_ROCKS} --texture-suffix -procedural
    DEPENDS orrery-demo-assets "${_template}"
    COMMENT "demo scene solar_system_procedural.xml"
    VERBATIM)
list(APPEND _outputs "${_out}/solar_system.xml" "${_out}/solar_system_procedural.xml")

add_custom_target(demo-scene ALL DEPENDS ${_outputs})
# Where tests, benchmarks and scripts/demo.sh find the built demo.
set(ORRERY_DEMO_DIR "${_out}" CACHE INTERNAL "Folder of the built demo scene")
