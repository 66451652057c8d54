# orrery::stage: the road from a scene file to a picture. Loads a scene with its models and
# decoded textures (the only place image files are read), builds the renderer's input from each
# evaluated frame (one colour rule, one camera conversion), presents the one HDR target through
# postfx or the plain resolve, draws offscreen and renders sequences; the interactive cameras.
# Depends on scene, render, postfx, stb (image decoding), libspng (PNG encoding) and fmt.
# docs/ARCHITECTURE.md draws the road.
find_package(fmt CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng) # PNG encoding (faster than stb_image_write)

orrery_add_library(stage SOURCES
    src/atomic_file.cpp
    src/camera.cpp
    src/compare.cpp
    src/frame_builder.cpp
    src/frame_stats.cpp
    src/image_file.cpp
    src/loaded_scene.cpp
    src/offscreen.cpp
    src/picking.cpp
    src/presenter.cpp
    src/sequence.cpp
    src/stage.cpp
    src/video.cpp)
target_link_libraries(orrery_stage
    PUBLIC orrery::scene orrery::render orrery::postfx glm::glm
    PRIVATE PkgConfig::STB PkgConfig::SPNG fmt::fmt Threads::Threads)
