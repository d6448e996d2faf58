cmake_minimum_required(VERSION 3.18)
project(gaitcycle VERSION 0.1.0 LANGUAGES CXX)

# PROJECT_IS_TOP_LEVEL exists from CMake 3.21 on.
if(DEFINED PROJECT_IS_TOP_LEVEL)
  set(GAITCYCLE_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
elseif(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(GAITCYCLE_IS_TOP_LEVEL ON)
else()
  set(GAITCYCLE_IS_TOP_LEVEL OFF)
endif()

# The library is always built; everything else defaults on only in gaitcycle's own build,
# so that a parent project using add_subdirectory() gets the library alone.
option(GAITCYCLE_BUILD_CLI "Build the gaitcycle command-line tool (needs CLI11)" ${GAITCYCLE_IS_TOP_LEVEL})
option(GAITCYCLE_BUILD_TESTS "Build the GoogleTest suite (needs GTest and the CLI)" ${GAITCYCLE_IS_TOP_LEVEL})
option(GAITCYCLE_BUILD_BENCHMARKS "Build the Google Benchmark executables" ${GAITCYCLE_IS_TOP_LEVEL})
option(GAITCYCLE_BUILD_EXAMPLES "Build the examples in-tree" ${GAITCYCLE_IS_TOP_LEVEL})
option(GAITCYCLE_INSTALL "Generate gaitcycle's install rules" ${GAITCYCLE_IS_TOP_LEVEL})
# Ipopt 3.11 makes two getrusage system calls for every timed task (src/ipopt_clock.cpp).
option(GAITCYCLE_IPOPT_WALL_CLOCK "Replace Ipopt's getrusage clocks by the steady clock" ON)
# The tool's start-up is mostly the dynamic loader's work on Ipopt's 18 shared libraries
# (README, Benchmarks): link what Debian ships as archives into the tool itself.
option(GAITCYCLE_STATIC_CLI
  "Link Ipopt, MUMPS and the C++ runtime into the gaitcycle tool; BLAS and LAPACK stay the machine's (static gaitcycle only)"
  ${GAITCYCLE_IS_TOP_LEVEL})
# The Python bindings (python/): AUTO builds them in gaitcycle's own build when pybind11 and
# a Python with numpy are found (python/CMakeLists.txt says which interpreter), ON insists
# (also as a subproject), OFF never.
set(GAITCYCLE_PYTHON AUTO CACHE STRING
  "Build the Python bindings: AUTO (at top level, when pybind11 and numpy are found), ON or OFF")
set_property(CACHE GAITCYCLE_PYTHON PROPERTY STRINGS AUTO ON OFF)
option(GAITCYCLE_FUZZ "Build the libFuzzer targets (clang only; scripts/fuzz)" OFF)
# BUILD_SHARED_LIBS (CMake's own switch, default OFF) chooses shared libraries.

if(GAITCYCLE_BUILD_TESTS AND NOT GAITCYCLE_BUILD_CLI)
  message(FATAL_ERROR "GAITCYCLE_BUILD_TESTS needs GAITCYCLE_BUILD_CLI (the suite runs the CLI)")
endif()

# Release by default, but only for our own build: a parent project's build type is its own.
if(GAITCYCLE_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Directory-scoped: applies to gaitcycle's targets, not to a parent's.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Warnings for our own targets only (no add_compile_options: it would reach a parent's).
function(gaitcycle_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
endfunction()

include(GNUInstallDirs)

# Dependencies: Debian packages, installed by scripts/setup-deps.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # public: the API speaks Eigen
find_package(Boost 1.74 REQUIRED)            # private, header-only: Odeint, Math
find_package(nlohmann_json 3 REQUIRED)       # private, header-only: problem files
find_package(NLopt REQUIRED)                 # private
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # private
find_package(Threads REQUIRED)               # private: the basin's worker threads

# Core library: model-agnostic (hybrid model interface, simulation, step map, solvers).
add_library(gaitcycle
  src/format.cpp
  src/echo.cpp
  src/schema.cpp
  src/option_checks.cpp
  src/parameters.cpp
  src/model_registry.cpp
  src/phase_integrator.cpp
  src/simulation.cpp
  src/stability.cpp
  src/newton.cpp
  src/input_file.cpp
  src/problem.cpp
  src/continuation_steps.cpp
  src/multiple_shooting_problem.cpp
  src/shooting_solver.cpp
  src/gait_search.cpp
  src/ivp_warm_start.cpp
  src/repeated_step_model.cpp
  src/continuation.cpp
  src/cascade.cpp
  src/guess_check.cpp
  src/feasibility.cpp
  src/gait_measures.cpp
  src/work_pool.cpp
  src/basin.cpp
  src/ipopt_clock.cpp
  src/version.cpp
)
add_library(gaitcycle::gaitcycle ALIAS gaitcycle)
target_compile_features(gaitcycle PUBLIC cxx_std_17)
target_include_directories(gaitcycle
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Header-only private dependencies are build-only: they are not part of the installed
# library's link interface. NLopt and Ipopt are (as link-only dependencies) when static.
target_link_libraries(gaitcycle
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:Boost::boost> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
          PkgConfig::IPOPT NLopt::nlopt Threads::Threads)
gaitcycle_set_warnings(gaitcycle)
# The commit for `gaitcycle --version`: taken at configure time, and only from a checkout
# of gaitcycle itself (not from a parent project's repository that vendors it).
set(GAITCYCLE_GIT_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE _git_failed
    OUTPUT_VARIABLE _git_top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT _git_failed)
    get_filename_component(_git_top "${_git_top}" REALPATH)
    get_filename_component(_source_dir "${PROJECT_SOURCE_DIR}" REALPATH)
  endif()
  if(NOT _git_failed AND _git_top STREQUAL _source_dir)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE _git_failed
      OUTPUT_VARIABLE _git_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NOT _git_failed)
      set(GAITCYCLE_GIT_COMMIT "${_git_commit}")
    endif()
  endif()
endif()
configure_file(src/version_strings.cpp.in ${PROJECT_BINARY_DIR}/generated/version_strings.cpp @ONLY)
target_sources(gaitcycle PRIVATE ${PROJECT_BINARY_DIR}/generated/version_strings.cpp)
target_link_libraries(gaitcycle PRIVATE ${CMAKE_DL_LIBS})  # dladdr (src/version.cpp)
if(GAITCYCLE_IPOPT_WALL_CLOCK)
  set_source_files_properties(src/ipopt_clock.cpp PROPERTIES
    COMPILE_DEFINITIONS GAITCYCLE_IPOPT_WALL_CLOCK)
endif()

# The walkers that ship with gaitcycle, built on the public interface only. Their registry
# header is public (include/gaitcycle/walkers/); the models themselves stay private.
add_library(gaitcycle_walkers
  problems/walkers/builtin_models.cpp
  problems/walkers/make_simplest.cpp
  problems/walkers/make_compass.cpp
  problems/walkers/make_curved.cpp
  problems/walkers/make_flat.cpp
  problems/walkers/make_kneed.cpp
)
add_library(gaitcycle::walkers ALIAS gaitcycle_walkers)
target_include_directories(gaitcycle_walkers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/problems/walkers)
target_link_libraries(gaitcycle_walkers PUBLIC gaitcycle)
gaitcycle_set_warnings(gaitcycle_walkers)

# Shared libraries: the ABI changes with every 0.x minor version.
set_target_properties(gaitcycle gaitcycle_walkers PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set_target_properties(gaitcycle_walkers PROPERTIES EXPORT_NAME walkers)

# Command-line tool, installed as bin/gaitcycle.
if(GAITCYCLE_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  # Everything of the tool but main(): a library, so that the tests and fuzz targets can
  # drive its parts (the pictures' scripts, the readers of its outputs) in-process.
  add_library(gaitcycle_cli_core STATIC
    src/cli/cli_common.cpp
    src/cli/output_path.cpp
    src/cli/report.cpp
    src/cli/find_command.cpp
    src/cli/find_outcome.cpp
    src/cli/continue_outcome.cpp
    src/cli/basin_summary.cpp
    src/cli/find_cycle.cpp
    src/cli/solvers.cpp
    src/cli/user_guess.cpp
    src/cli/simulate_command.cpp
    src/cli/models_command.cpp
    src/cli/continue_command.cpp
    src/cli/plot_command.cpp
    src/cli/plot_files.cpp
    src/cli/gnuplot_runner.cpp
    src/cli/plot_text.cpp
    src/cli/plot_table.cpp
    src/cli/drawn_gait.cpp
    src/cli/walk_table.cpp
    src/cli/walker_poses.cpp
    src/cli/branch_file.cpp
    src/cli/basin_file.cpp
    src/cli/plot_angles.cpp
    src/cli/plot_phase.cpp
    src/cli/plot_multipliers.cpp
    src/cli/plot_branch.cpp
    src/cli/plot_walk.cpp
    src/cli/plot_basin.cpp
    src/cli/default_gait.cpp
    src/cli/stop_signal.cpp
    src/cli/progress_reporter.cpp
    src/cli/atomic_file_writer.cpp
    src/cli/basin_flags.cpp
    src/cli/basin_csv.cpp
    src/cli/basin_command.cpp
    src/cli/basin_merge_command.cpp
    src/cli/basin_rows.cpp
  )
  target_include_directories(gaitcycle_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
    ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
  target_link_libraries(gaitcycle_cli_core PUBLIC gaitcycle gaitcycle_walkers
    nlohmann_json::nlohmann_json CLI11::CLI11)
  gaitcycle_set_warnings(gaitcycle_cli_core)
  add_executable(gaitcycle_cli src/cli/main.cpp)
  set_target_properties(gaitcycle_cli PROPERTIES OUTPUT_NAME gaitcycle)
  target_link_libraries(gaitcycle_cli PRIVATE gaitcycle_cli_core)
  gaitcycle_set_warnings(gaitcycle_cli)
  if(GAITCYCLE_STATIC_CLI AND NOT BUILD_SHARED_LIBS)
    include(cmake/GaitcycleStaticSolvers.cmake)
    gaitcycle_link_solvers_statically(gaitcycle_cli)
  endif()
  if(BUILD_SHARED_LIBS)
    file(RELATIVE_PATH _gaitcycle_bin_to_lib
      ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
    set_target_properties(gaitcycle_cli PROPERTIES INSTALL_RPATH "\$ORIGIN/${_gaitcycle_bin_to_lib}")
  endif()
endif()

if(GAITCYCLE_INSTALL)
  include(cmake/GaitcycleInstall.cmake)
endif()

if(GAITCYCLE_BUILD_EXAMPLES)
  # examples/ is a standalone project; in-tree it uses the targets above.
  add_subdirectory(examples)
endif()
if(GAITCYCLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After the libraries, the CLI and enable_testing(): the bindings build PIC copies of the
# libraries from their targets' properties, and their tests run the CLI.
if(GAITCYCLE_PYTHON STREQUAL "AUTO")
  if(GAITCYCLE_IS_TOP_LEVEL)
    add_subdirectory(python)
  endif()
elseif(GAITCYCLE_PYTHON)
  add_subdirectory(python)
endif()

if(GAITCYCLE_FUZZ OR GAITCYCLE_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
if(GAITCYCLE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
