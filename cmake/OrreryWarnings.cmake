# orrery::warnings: an interface target every first-party target links PRIVATE.
# Third-party code (the generated glad loader, system headers) never sees these flags.
add_library(orrery_warnings INTERFACE)
add_library(orrery::warnings ALIAS orrery_warnings)
target_compile_options(orrery_warnings INTERFACE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion>
    # Descriptor structs are filled with designated initialisers ({.width = w, .label = "x"}) that
    # name only what differs from the member defaults; GCC 12 would warn about every member left
    # to its default.
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wno-missing-field-initializers>)
if(ORRERY_WARNINGS_AS_ERRORS)
    target_compile_options(orrery_warnings INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Werror>)
endif()
