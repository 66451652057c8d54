# The programs: thin mains (argument parsing, mode selection, reporting) over the libraries. Each
# needs some libraries; a partial build (ORRERY_LIBS) simply skips the others.
function(orrery_app_if dir)
    foreach(lib IN LISTS ARGN)
        if(NOT lib IN_LIST ORRERY_ENABLED_LIBS)
            message(STATUS "apps/${dir}: skipped (needs ${lib})")
            return()
        endif()
    endforeach()
    add_subdirectory(${dir})
endfunction()

orrery_app_if(generator geometry)
orrery_app_if(glinfo stage)
orrery_app_if(compare stage)
orrery_app_if(engine viewer)
orrery_app_if(demo-assets demo stage)
