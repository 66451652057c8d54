# The Debian package: `cpack -G DEB` in a configured and built tree (the release preset:
# `cmake --preset release && cmake --build build/release && cd build/release && cpack -G DEB`)
# makes orrery_<version>_amd64.deb from the install rules (cmake/OrreryInstall.cmake): the
# programs, the static libraries, their headers, the CMake package files and the man pages.
# Depends is computed from the programs by dpkg-shlibdeps; the -dev packages a C++ user of the
# libraries needs for find_package(orrery) are Recommends. tests/package checks the result.
set(CPACK_PACKAGE_NAME "orrery")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "The Orrery scene engine: generator (primitives to model files), engine (XML scenes in a \
window or rendered headless to PNG through EGL or OSMesa), orrery-glinfo, and the static C++ \
libraries orrery::geometry, scene, render, postfx and stage with their headers and CMake \
package files (find_package(orrery)).")
set(CPACK_PACKAGE_CONTACT "Orrery maintainers <orrery@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT") # orrery_0.2.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "cmake, g++, pkg-config, libglm-dev, libfmt-dev, libtinyxml2-dev, libstb-dev, libspng-dev, libtinygltf-dev, libegl-dev, libosmesa6-dev")
set(CPACK_DEBIAN_COMPRESSION_TYPE "gzip") # fast: the test suite builds the package too
set(CPACK_STRIP_FILES ON)                 # the programs, as Debian ships them (not the .a files)
set(CPACK_PACKAGE_DIRECTORY "${CMAKE_BINARY_DIR}/package")
set(CPACK_OUTPUT_CONFIG_FILE "${CMAKE_BINARY_DIR}/CPackConfig.cmake")
include(CPack)
