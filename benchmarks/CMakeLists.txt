# One folder per library, one executable per folder: bench_<library> (scripts/bench.sh runs them).
foreach(lib IN LISTS ORRERY_ENABLED_LIBS)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt")
        add_subdirectory(${lib})
    endif()
endforeach()
