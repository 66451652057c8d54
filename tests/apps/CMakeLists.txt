# Command-line tests of the programs in apps/: each folder is added when its program is built.
if(TARGET generator)
    add_subdirectory(generator)
endif()
if(TARGET engine)
    add_subdirectory(engine)
endif()
