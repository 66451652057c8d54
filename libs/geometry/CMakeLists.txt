# orrery::geometry: meshes and the generators. Depends on GLM only: no GL, no XML.
orrery_add_library(geometry SOURCES
    src/mesh.cpp)
target_link_libraries(orrery_geometry PUBLIC glm::glm)
