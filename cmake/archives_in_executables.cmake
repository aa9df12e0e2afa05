# Executables link the archive of a library that Debian ships both ways, shared objects
# (the Python module) its shared library. Each shared library a process loads costs its
# mapping, relocations and page faults of its own at every start: SUNDIALS, yaml-cpp and
# SQLite as archives took 0.85 ms off the start of every `truckopt` process on a virtual
# machine (bench/README.md, eighth pass). Where no archive is installed, every target links
# the shared library.
#
# truckopt_archive_in_executables(<out-var> <shared library or target> <archive file name>)
function(truckopt_archive_in_executables out shared archive)
  string(MAKE_C_IDENTIFIER "TRUCKOPT_ARCHIVE_${archive}" found)
  find_library(${found} NAMES ${archive})
  if(${found})
    set(${out} "$<IF:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>,${${found}},${shared}>" PARENT_SCOPE)
  else()
    set(${out} "${shared}" PARENT_SCOPE)
  endif()
endfunction()
