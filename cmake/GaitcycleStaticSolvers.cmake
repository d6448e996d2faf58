# gaitcycle_link_solvers_statically(<executable>)
#
# Links Ipopt and what it needs into an executable from Debian's static archives: Ipopt
# (coinor-libipopt-dev), the sequential MUMPS with its PORD ordering and MPI stub
# (libmumps-seq-dev), SCOTCH with esmumps and its compressors (libscotch-dev, zlib1g-dev,
# libbz2-dev, liblzma-dev; shared if they are missing), and the C++ and GCC runtimes.
# What Debian ships only shared stays shared: NLopt, libc, libm. BLAS and LAPACK stay
# shared too, with the Fortran runtime they need: they are the ones the machine selects
# (Debian's alternatives: the reference ones or OpenBLAS, which rounds differently), the
# ones the Python module loads through libipopt.so (Debian's libipopt.a and libblas.a
# are not position-independent, so the module cannot take them in) and numpy loads, so
# that the tool's numbers are the module's to the last bit on every machine. That takes
# the tool from 20 shared libraries to 8, and most of the dynamic loader's work with them
# (README, Benchmarks). Ipopt's clocks (src/ipopt_clock.cpp) are then replaced with
# -Wl,--wrap. If an archive is missing, the executable stays as it was (Ipopt shared) and
# a status message says so.
function(gaitcycle_link_solvers_statically target)
  set(_archives)
  foreach(_name ipopt dmumps_seq mumps_common_seq mpiseq_seq pord_seq)
    find_library(GAITCYCLE_STATIC_${_name} NAMES lib${_name}.a)
    if(NOT GAITCYCLE_STATIC_${_name})
      message(STATUS "gaitcycle: lib${_name}.a not found: ${target} links Ipopt shared")
      return()
    endif()
    list(APPEND _archives ${GAITCYCLE_STATIC_${_name}})
  endforeach()
  # libblas.so and liblapack.so: the alternatives' development links (libblas.so.3 and
  # liblapack.so.3 at run time).
  set(_shared)
  foreach(_name lapack blas)
    find_library(GAITCYCLE_SHARED_${_name} NAMES ${_name})
    if(NOT GAITCYCLE_SHARED_${_name})
      message(STATUS "gaitcycle: lib${_name} not found: ${target} links Ipopt shared")
      return()
    endif()
    list(APPEND _shared ${GAITCYCLE_SHARED_${_name}})
  endforeach()
  list(APPEND _shared gfortran)
  # SCOTCH (MUMPS's orderings, through esmumps) and the compressors it reads graphs with:
  # static from libscotch-dev if it is installed, else shared (libscotch-7.0 alone has no
  # unversioned name).
  set(_scotch)
  foreach(_name esmumps scotch scotcherr z bz2 lzma)
    find_library(GAITCYCLE_STATIC_${_name} NAMES lib${_name}.a)
    list(APPEND _scotch ${GAITCYCLE_STATIC_${_name}})
  endforeach()
  if(_scotch MATCHES "NOTFOUND")
    foreach(_name esmumps scotch scotcherr)
      find_library(GAITCYCLE_SHARED_${_name} NAMES ${_name} ${_name}-7.0)
      if(NOT GAITCYCLE_SHARED_${_name})
        message(STATUS "gaitcycle: lib${_name} not found: ${target} links Ipopt shared")
        return()
      endif()
      list(APPEND _shared ${GAITCYCLE_SHARED_${_name}})
    endforeach()
  else()
    list(APPEND _archives ${_scotch})
  endif()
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
  message(STATUS "gaitcycle: ${target} links Ipopt and MUMPS statically, BLAS and LAPACK shared")
endfunction()
