# gaitcycle's Python bindings: the package gaitcycle (gaitcycle/*.py) around the pybind11
# extension module gaitcycle._gaitcycle, assembled in ${CMAKE_CURRENT_BINARY_DIR}/gaitcycle
# (so that PYTHONPATH=build/python imports it) and installed into the prefix's Python
# package directory. Included from the top-level CMakeLists.txt for GAITCYCLE_PYTHON ON,
# or AUTO at top level (then anything missing turns the bindings off with a message).

if(GAITCYCLE_PYTHON STREQUAL "AUTO")
  set(_gaitcycle_python_missing STATUS)
else()
  set(_gaitcycle_python_missing FATAL_ERROR)
endif()

# The interpreter: -DPython_EXECUTABLE=... if given, else Debian's /usr/bin/python3 where it
# exists, because that is the one scripts/setup-deps installs numpy, pytest and matplotlib
# for (the first python3 on PATH may be another one, e.g. a pyenv shim without numpy).
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bindings are built for")
endif()
find_package(Python 3.7 COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(${_gaitcycle_python_missing}
    "gaitcycle: no Python with its development files: no Python bindings "
    "(scripts/setup-deps installs python3-dev)")
  return()
endif()
# pybind11 after FindPython: it then builds for that interpreter.
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(${_gaitcycle_python_missing}
    "gaitcycle: pybind11 not found: no Python bindings (scripts/setup-deps installs pybind11-dev)")
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy"
  RESULT_VARIABLE _gaitcycle_no_numpy OUTPUT_QUIET ERROR_QUIET)
if(_gaitcycle_no_numpy)
  message(${_gaitcycle_python_missing}
    "gaitcycle: ${Python_EXECUTABLE} cannot import numpy: no Python bindings "
    "(scripts/setup-deps installs python3-numpy; -DPython_EXECUTABLE=... picks another Python)")
  return()
endif()
message(STATUS "gaitcycle: Python bindings for ${Python_EXECUTABLE} (Python ${Python_VERSION})")

# The extension module is a shared object. A static gaitcycle is built without -fPIC (the
# CLI and the benchmarks are measured that way), so the module links PIC copies of the two
# libraries, made from the targets' own sources and settings; shared libraries are PIC
# already and are linked as they are.
function(gaitcycle_pic_copy target copy)
  get_target_property(sources ${target} SOURCES)
  get_target_property(source_dir ${target} SOURCE_DIR)
  set(absolute)
  foreach(source IN LISTS sources)
    if(IS_ABSOLUTE "${source}")
      list(APPEND absolute "${source}")
    else()
      list(APPEND absolute "${source_dir}/${source}")
    endif()
  endforeach()
  add_library(${copy} STATIC ${absolute})
  foreach(property INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS COMPILE_FEATURES
                   INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS
                   INTERFACE_COMPILE_FEATURES LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(value ${target} ${property})
    if(value)
      # The walkers link the core: their copy links the core's copy.
      list(TRANSFORM value REPLACE "^gaitcycle$" gaitcycle_python_core)
      set_property(TARGET ${copy} PROPERTY ${property} "${value}")
    endif()
  endforeach()
  set_target_properties(${copy} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

if(BUILD_SHARED_LIBS)
  set(_gaitcycle_python_libraries gaitcycle gaitcycle_walkers)
else()
  gaitcycle_pic_copy(gaitcycle gaitcycle_python_core)
  gaitcycle_pic_copy(gaitcycle_walkers gaitcycle_python_walkers)
  set(_gaitcycle_python_libraries gaitcycle_python_walkers gaitcycle_python_core)
endif()

set(GAITCYCLE_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/gaitcycle)

# The module. Besides the library it compiles the src/cli units that hold the application
# logic the CLI and the bindings share (`find`'s checks and routes, the two solvers behind
# one result, the period-K route of `find --cycle-steps`, `continue`'s checks and start,
# `basin`'s default gait, checks and summary, the --json objects), so that a Python result
# and its messages are the CLI's by construction, not by a copy of its code.
pybind11_add_module(gaitcycle_python MODULE
  src/module.cpp
  src/problem_binding.cpp
  src/solve_binding.cpp
  src/walk_binding.cpp
  src/branch_binding.cpp
  src/basin_binding.cpp
  src/binding_common.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/find_outcome.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/continue_outcome.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/basin_summary.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/user_guess.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/solvers.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/find_cycle.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/default_gait.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/report.cpp
)
set_target_properties(gaitcycle_python PROPERTIES
  OUTPUT_NAME _gaitcycle
  LIBRARY_OUTPUT_DIRECTORY ${GAITCYCLE_PYTHON_PACKAGE_DIR})
target_include_directories(gaitcycle_python PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(gaitcycle_python PRIVATE ${_gaitcycle_python_libraries}
  nlohmann_json::nlohmann_json Threads::Threads)
if(NOT BUILD_SHARED_LIBS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # The static libraries' symbols stay inside the module.
  target_link_options(gaitcycle_python PRIVATE "LINKER:--exclude-libs,ALL")
endif()
gaitcycle_set_warnings(gaitcycle_python)

# The package's Python files, copied beside the module at build time.
set(_gaitcycle_python_files __init__.py _problem.py _results.py _api.py)
set(_gaitcycle_python_copies)
foreach(file IN LISTS _gaitcycle_python_files)
  add_custom_command(OUTPUT ${GAITCYCLE_PYTHON_PACKAGE_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different
            ${CMAKE_CURRENT_SOURCE_DIR}/gaitcycle/${file} ${GAITCYCLE_PYTHON_PACKAGE_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gaitcycle/${file}
    COMMENT "Copying gaitcycle/${file}")
  list(APPEND _gaitcycle_python_copies ${GAITCYCLE_PYTHON_PACKAGE_DIR}/${file})
endforeach()
# Which Python the module was built for, so that another one importing the package is told
# so (a pyenv python3 before Debian's on PATH, say) instead of failing obscurely.
configure_file(gaitcycle/_build_info.py.in ${GAITCYCLE_PYTHON_PACKAGE_DIR}/_build_info.py @ONLY)
add_custom_target(gaitcycle_python_files ALL DEPENDS ${_gaitcycle_python_copies})
add_dependencies(gaitcycle_python gaitcycle_python_files)

# Install: into the prefix's package directory of that Python, e.g.
# lib/python3.11/dist-packages (Debian's, on sys.path for the prefix /usr/local) or
# lib/python3.11/site-packages elsewhere. Component "python".
if(GAITCYCLE_INSTALL)
  execute_process(COMMAND ${Python_EXECUTABLE} -c
      "import sys, sysconfig; print('lib/python%d.%d/%s' % (sys.version_info[0], sys.version_info[1], 'dist-packages' if 'deb_system' in sysconfig.get_scheme_names() else 'site-packages'))"
    OUTPUT_VARIABLE _gaitcycle_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(GAITCYCLE_PYTHON_INSTALL_DIR "${_gaitcycle_python_dir}" CACHE STRING
    "Where the gaitcycle package is installed, relative to the prefix")
  install(TARGETS gaitcycle_python LIBRARY DESTINATION ${GAITCYCLE_PYTHON_INSTALL_DIR}/gaitcycle
    COMPONENT python)
  list(TRANSFORM _gaitcycle_python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/gaitcycle/
    OUTPUT_VARIABLE _gaitcycle_python_sources)
  install(FILES ${_gaitcycle_python_sources} ${GAITCYCLE_PYTHON_PACKAGE_DIR}/_build_info.py
    DESTINATION ${GAITCYCLE_PYTHON_INSTALL_DIR}/gaitcycle COMPONENT python)
  if(BUILD_SHARED_LIBS)
    file(RELATIVE_PATH _gaitcycle_python_to_lib
      ${CMAKE_INSTALL_PREFIX}/${GAITCYCLE_PYTHON_INSTALL_DIR}/gaitcycle ${CMAKE_INSTALL_FULL_LIBDIR})
    set_target_properties(gaitcycle_python PROPERTIES
      INSTALL_RPATH "\$ORIGIN/${_gaitcycle_python_to_lib}")
  endif()
endif()

# Tests: python/tests with pytest, one ctest per test file (label python), the example
# scripts (label python), and the installed package (labels python and install).
if(GAITCYCLE_BUILD_TESTS)
  include(tests/PythonTests.cmake)
endif()
