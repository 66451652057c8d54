# The window mode's pure parts (cameras), a library so that tests/app can test them without a
# window. Included from apps/engine/CMakeLists.txt.
add_library(orrery_engine_interactive STATIC ${CMAKE_CURRENT_LIST_DIR}/camera.cpp)
target_include_directories(orrery_engine_interactive PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(orrery_engine_interactive PUBLIC orrery::geometry glm::glm
                                                PRIVATE orrery::warnings)
