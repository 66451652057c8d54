# The Debian package's test steps (tests/package/tests.cmake registers them):
#   cmake -DSTEP=cpack -DBUILD=<orrery build> -DCPACK=... -P run.cmake
#       runs `cpack -G DEB` in the build tree (CPACK_PACKAGE_DIRECTORY: <build>/package);
#   cmake -DSTEP=check -DBUILD=... -DVERSION=... -DWORK=<folder> -P run.cmake
#       checks the .deb's fields and contents, unpacks it with dpkg-deb -x and runs the unpacked
#       engine --version, generator, a headless render and orrery-compare from there.
# Either step skips (prints "SKIP:" for ctest's SKIP_REGULAR_EXPRESSION) when a tool is missing
# or, for check, when the package was not built.
cmake_minimum_required(VERSION 3.25)

function(run what out_var)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "package: ${what} failed (${status}):\n${out}\n${err}")
    endif()
    set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(skip why)
    message("SKIP: ${why}")
endfunction()

foreach(tool IN ITEMS dpkg-deb dpkg-shlibdeps)
    find_program(_tool_${tool} ${tool})
    if(NOT _tool_${tool})
        skip("${tool} is not installed (Debian: dpkg-dev), so no .deb can be made or unpacked")
        return()
    endif()
endforeach()

if(STEP STREQUAL "cpack")
    if(NOT CPACK OR NOT EXISTS "${CPACK}")
        skip("cpack is not installed")
        return()
    endif()
    file(REMOVE_RECURSE "${BUILD}/package")
    run("cpack -G DEB" out "${CPACK}" -G DEB --config "${BUILD}/CPackConfig.cmake")
    message(STATUS "${out}")
    return()
endif()

file(GLOB debs "${BUILD}/package/orrery_${VERSION}_*.deb")
if(NOT debs)
    skip("no ${BUILD}/package/orrery_${VERSION}_*.deb: the package was not built")
    return()
endif()
list(GET debs 0 deb)
get_filename_component(deb_name "${deb}" NAME)
if(NOT deb_name MATCHES "^orrery_${VERSION}_amd64\\.deb$" AND NOT deb_name MATCHES "^orrery_${VERSION}_[a-z0-9]+\\.deb$")
    message(FATAL_ERROR "package: unexpected file name ${deb_name}")
endif()

# Control fields: Depends computed by dpkg-shlibdeps names the libraries the programs link.
run("dpkg-deb --field" fields dpkg-deb --field "${deb}" Package Version Depends)
foreach(expected IN ITEMS "Package: orrery" "Version: ${VERSION}" "libc6" "libegl1" "libosmesa6"
                          "libglfw3")
    string(FIND "${fields}" "${expected}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "package: the control fields lack '${expected}':\n${fields}")
    endif()
endforeach()

# Contents: programs, libraries, headers, CMake files, man pages.
run("dpkg-deb --contents" contents dpkg-deb --contents "${deb}")
foreach(expected IN ITEMS
        "./usr/bin/engine" "./usr/bin/generator" "./usr/bin/orrery-glinfo"
        "./usr/bin/orrery-compare"
        "/liborrery_geometry.a" "/liborrery_stage.a" "/liborrery_glad.a"
        "./usr/include/orrery/geometry/primitives.hpp"
        "./usr/include/orrery/render/headless_context.hpp"
        "/cmake/orrery/orreryConfig.cmake" "/cmake/orrery/orreryConfigVersion.cmake"
        "/cmake/orrery/orrery-render-targets.cmake"
        "./usr/share/man/man1/engine.1.gz" "./usr/share/man/man1/generator.1.gz"
        "./usr/share/man/man1/orrery-glinfo.1.gz" "./usr/share/man/man1/orrery-compare.1.gz")
    string(FIND "${contents}" "${expected}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "package: ${deb_name} has no ${expected}:\n${contents}")
    endif()
endforeach()

# Unpacked, the programs run from there.
set(root "${WORK}/root")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
run("dpkg-deb -x" ignored dpkg-deb -x "${deb}" "${root}")
run("engine --version" version "${root}/usr/bin/engine" --version)
if(NOT version MATCHES "^engine \\(Orrery\\) ${VERSION}\n")
    message(FATAL_ERROR "package: the unpacked engine --version says '${version}'")
endif()
run("generator sphere" ignored "${root}/usr/bin/generator" sphere 1 24 12 "${WORK}/sphere.3d")
file(WRITE "${WORK}/sphere.xml" [=[<world>
  <window width="64" height="64"/>
  <camera>
    <position x="0" y="0" z="4"/>
    <lookAt x="0" y="0" z="0"/>
    <up x="0" y="1" z="0"/>
    <projection fov="60" near="1" far="100"/>
  </camera>
  <lights><light type="point" posx="2" posy="2" posz="4"/></lights>
  <group><models><model file="sphere.3d"/></models></group>
</world>
]=])
run("engine --headless" ignored "${root}/usr/bin/engine" "${WORK}/sphere.xml" --headless
    -o "${WORK}/sphere.png")
file(READ "${WORK}/sphere.png" signature LIMIT 8 HEX)
file(SIZE "${WORK}/sphere.png" size)
if(NOT signature STREQUAL "89504e470d0a1a0a" OR size LESS 200)
    message(FATAL_ERROR "package: the unpacked engine wrote no PNG (${size} bytes)")
endif()
# orrery-compare from the package: the render against itself is a perfect match (exit 0).
run("orrery-compare" compared "${root}/usr/bin/orrery-compare" "${WORK}/sphere.png"
    "${WORK}/sphere.png" --min-f 1 --max-colour 0)
if(NOT compared MATCHES "^F 1.000 ")
    message(FATAL_ERROR "package: the unpacked orrery-compare says '${compared}'")
endif()
message(STATUS "package: ${deb_name}: fields, contents, engine --version, a headless render and "
               "orrery-compare ok")
