# orrery::demo: the demo scene's content, generated at build time by apps/demo-assets: procedural
# planet textures and the asteroid belt spliced into scenes/solar_system.xml. Depends on render
# (its Image type) and GLM. Not part of the engine; internal to the demo.
orrery_add_library(demo SOURCES
    src/belt.cpp
    src/procedural.cpp)
target_link_libraries(orrery_demo PUBLIC orrery::render glm::glm)
