# cmake -DHELP2MAN=... -DGZIP=... -DPROGRAM=... -DNAME="what it does" -DOUTPUT=page.1.gz
#       -P OrreryManPage.cmake
# One man page from the program's --help and --version, compressed as Debian ships man pages
# (gzip -9n: no name or time stamp, so the page is the same for the same program).
get_filename_component(_name "${PROGRAM}" NAME)
get_filename_component(_dir "${OUTPUT}" DIRECTORY)
file(MAKE_DIRECTORY "${_dir}")
set(_plain "${_dir}/${_name}.1")
execute_process(
    COMMAND "${HELP2MAN}" --no-info --no-discard-stderr --section 1
            --source "Orrery" --name "${NAME}" --output "${_plain}" "${PROGRAM}"
    RESULT_VARIABLE _status ERROR_VARIABLE _err)
if(NOT _status EQUAL 0)
    message(FATAL_ERROR "help2man failed for ${PROGRAM}: ${_err}")
endif()
execute_process(COMMAND "${GZIP}" -9nf "${_plain}" RESULT_VARIABLE _status)
if(NOT _status EQUAL 0)
    message(FATAL_ERROR "gzip failed for ${_plain}")
endif()
