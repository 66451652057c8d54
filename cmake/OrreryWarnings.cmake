# orrery::warnings: an interface target every first-party target links PRIVATE.
# Third-party code (the generated glad loader, system headers) never sees these flags.
add_library(orrery_warnings INTERFACE)
add_library(orrery::warnings ALIAS orrery_warnings)
target_compile_options(orrery_warnings INTERFACE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion>
    # Descriptor structs are filled with designated initialisers ({.width = w, .label = "x"}) that
    # name only what differs from the member defaults; GCC 12 would warn about every member left
    # to its default.
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wno-missing-field-initializers>
    # GCC 12 at -O3 (the release preset) warns on `"text" + std::string` that memcpy may overlap
    # (-Wrestrict): a false positive of its std::operator+ inlining (GCC bug 105329, fixed in 13),
    # hit by ordinary message-building code. Off for GCC before 13 only.
    $<$<AND:$<COMPILE_LANG_AND_ID:CXX,GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(ORRERY_WARNINGS_AS_ERRORS)
    target_compile_options(orrery_warnings INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Werror>)
endif()
