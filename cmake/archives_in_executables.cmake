# Executables link the archive of a library that Debian ships both ways, shared objects
# (the Python module) its shared library. Each shared library a process loads costs its
# mapping, relocations and page faults of its own at every start: SUNDIALS, yaml-cpp and
# SQLite as archives took 0.85 ms off the start of every `truckopt` process on a virtual
# machine (bench/README.md, eighth pass). Only an archive beside the shared library is
# taken (never another installation's); where there is none, or with the option off (for an
# archive built without -fPIC/-fPIE, which a PIE executable cannot link), every target
# links the shared library.
option(TRUCKOPT_ARCHIVES_IN_EXECUTABLES "Executables link SUNDIALS, yaml-cpp and SQLite from their archives" ON)
find_package(Threads REQUIRED)

# truckopt_archive_in_executables(<out-var> <shared library file or imported target> <archive file name>)
function(truckopt_archive_in_executables out shared archive)
  set(${out} "${shared}" PARENT_SCOPE)
  if(NOT TRUCKOPT_ARCHIVES_IN_EXECUTABLES)
    return()
  endif()
  set(library "${shared}")
  if(TARGET ${shared})
    get_target_property(library ${shared} LOCATION)
  endif()
  get_filename_component(folder "${library}" DIRECTORY)
  string(MAKE_C_IDENTIFIER "TRUCKOPT_ARCHIVE_${archive}" found)
  find_library(${found} NAMES ${archive} HINTS "${folder}" NO_DEFAULT_PATH)
  if(NOT ${found})
    return()
  endif()
  # An imported target, so that executables keep what the shared one gave them (its include
  # directories), and get what an archive needs besides (the shared library's own links).
  string(MAKE_C_IDENTIFIER "truckopt_archive_${archive}" target)
  if(NOT TARGET ${target})
    add_library(${target} STATIC IMPORTED GLOBAL)
    set_target_properties(${target} PROPERTIES IMPORTED_LOCATION "${${found}}"
                          INTERFACE_LINK_LIBRARIES "Threads::Threads;${CMAKE_DL_LIBS};m")
    if(TARGET ${shared})
      get_target_property(includes ${shared} INTERFACE_INCLUDE_DIRECTORIES)
      if(includes)
        set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${includes}")
      endif()
    endif()
  endif()
  set(${out} "$<IF:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>,${target},${shared}>" PARENT_SCOPE)
endfunction()

# The command-line program (and the test programs, to run as it does) carries the C++
# runtime as well (-static-libstdc++): loading libstdc++ and relocating against it cost
# every `truckopt` process about 1 ms of its start on a virtual machine (bench/README.md,
# ninth pass). Its symbols stay inside the program (--exclude-libs), and the program offers
# the modules truckopt's symbols only (cmake/program_exports.list), so a module opened later
# (pagmo, NLopt, Ipopt, Ceres, OpenMPI) and its libraries bind the shared libstdc++ they were
# built against and never the program's copy of its code. The two copies (on Debian 12 both
# of GCC 12) share what the C library holds (malloc, stdio, threads); exceptions and types
# cross between them by name (libstdc++ compares type_info names:
# __GXX_MERGED_TYPEINFO_NAMES is 0 on GNU/Linux; tests/problems/pagmo_solver_test.cpp
# throws both ways through libpagmo), and the loader gives the shared copy the program's
# terminate handler (problems/module_loader.cpp).
# Left as it is: each copy counts the exceptions in flight on its own thread for itself, so
# after one thrown by one copy is caught by the other (NLopt's and Ipopt's callbacks catch
# what a Problem throws; the program catches pagmo's refusals) std::uncaught_exceptions()
# is off by one. Nothing in truckopt reads it; libstdc++'s stream sentries skip the flush
# of a unit-buffered stream while it is not 0, which for the standard streams, written
# through to stdio, changes nothing. libgcc_s stays shared: one unwinder for the whole
# process. Not with the sanitizers, whose runtimes take over what the shared one provides.
option(TRUCKOPT_STATIC_CXX_RUNTIME "The truckopt program links libstdc++ statically" ON)
set(TRUCKOPT_CARRIES_CXX_RUNTIME OFF)  # whether it does in this build
if(TRUCKOPT_STATIC_CXX_RUNTIME AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND NOT CMAKE_EXE_LINKER_FLAGS MATCHES "-fsanitize")
  set(TRUCKOPT_CARRIES_CXX_RUNTIME ON)
endif()
function(truckopt_static_cxx_runtime target)
  if(TRUCKOPT_CARRIES_CXX_RUNTIME)
    target_link_options(${target} PRIVATE -static-libstdc++ LINKER:--exclude-libs,libstdc++.a)
  endif()
endfunction()
