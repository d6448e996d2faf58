# gaitcycle_link_solvers_statically(<executable>)
#
# Links Ipopt and what it needs into an executable from Debian's static archives: Ipopt
# (coinor-libipopt-dev), the sequential MUMPS with its PORD ordering and MPI stub
# (libmumps-seq-dev), LAPACK and the reference BLAS (liblapack-dev, libblas-dev), the
# Fortran runtime (gfortran's libgfortran.a, libquadmath.a), and the C++ and GCC runtimes.
# What Debian ships only shared stays shared: SCOTCH (MUMPS's orderings, through esmumps),
# NLopt, libc, libm. That takes the tool from 20 shared libraries to 10, and the dynamic
# loader's work with them (README, Benchmarks). Ipopt's clocks (src/ipopt_clock.cpp) are
# then replaced with -Wl,--wrap. If an archive is missing, the executable stays as it was
# (Ipopt shared) and a status message says so.
function(gaitcycle_link_solvers_statically target)
  set(_archives)
  foreach(_name ipopt dmumps_seq mumps_common_seq mpiseq_seq pord_seq lapack blas)
    find_library(GAITCYCLE_STATIC_${_name} NAMES lib${_name}.a)
    if(NOT GAITCYCLE_STATIC_${_name})
      message(STATUS "gaitcycle: lib${_name}.a not found: ${target} links Ipopt shared")
      return()
    endif()
    list(APPEND _archives ${GAITCYCLE_STATIC_${_name}})
  endforeach()
  foreach(_name gfortran quadmath)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${_name}.a
                    OUTPUT_VARIABLE _path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${_path}" OR NOT EXISTS "${_path}")
      message(STATUS "gaitcycle: lib${_name}.a not found: ${target} links Ipopt shared")
      return()
    endif()
    list(APPEND _archives ${_path})
  endforeach()
  set(_shared)
  foreach(_name esmumps scotch scotcherr)
    # Debian's libscotch-7.0 has no unversioned symlink without libscotch-dev.
    find_library(GAITCYCLE_SHARED_${_name} NAMES ${_name} ${_name}-7.0)
    if(NOT GAITCYCLE_SHARED_${_name})
      message(STATUS "gaitcycle: lib${_name} not found: ${target} links Ipopt shared")
      return()
    endif()
    list(APPEND _shared ${GAITCYCLE_SHARED_${_name}})
  endforeach()
  # The archives come after the target's own libraries (libgaitcycle.a among them) and
  # before the shared Ipopt that libgaitcycle.a's link interface appends, so they resolve
  # its references; --as-needed then drops the shared libraries nothing needs.
  target_link_options(${target} PRIVATE -Wl,--as-needed -static-libstdc++ -static-libgcc)
  if(GAITCYCLE_IPOPT_WALL_CLOCK)
    target_link_options(${target} PRIVATE
      -Wl,--wrap=_ZN5Ipopt7CpuTimeEv -Wl,--wrap=_ZN5Ipopt7SysTimeEv)
  endif()
  target_link_libraries(${target} PRIVATE
    -Wl,--start-group ${_archives} -Wl,--end-group ${_shared})
  message(STATUS "gaitcycle: ${target} links Ipopt, MUMPS, LAPACK, BLAS statically")
endfunction()
