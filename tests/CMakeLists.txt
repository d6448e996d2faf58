find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)  # the plot tests read back the PNG pixels gnuplot wrote
include(GoogleTest)

add_executable(gaitcycle_tests
  test_model_jacobians.cpp
  test_walker_physics.cpp
  test_paper_appendix.cpp
  test_feet_physics.cpp
  test_simulation_events.cpp
  test_step_map.cpp
  test_fixed_points.cpp
  test_problem_file.cpp
  test_shooting.cpp
  test_table_one.cpp
  test_gait_search.cpp
  test_continuation.cpp
  test_cli.cpp
  test_dop853.cpp
  test_trust.cpp
  test_kneed.cpp
  test_model_errors.cpp
  test_cli_trust.cpp
  test_sweep.cpp
  test_plot.cpp
  test_basin.cpp
  test_basin_cli.cpp
  test_hidden_heel_strike.cpp
  test_bad_inputs.cpp
  test_interrupts.cpp
  test_output_files.cpp
  test_limits.cpp
  test_plot_safety.cpp
  test_gait_measures.cpp
  test_simulate_gait.cpp
  test_guess_check.cpp
  test_swing_clearance.cpp
  test_echo_utf8.cpp
  test_version.cpp
)
# The tests look inside the built-in walkers (problems/walkers) and use the example's model.
target_include_directories(gaitcycle_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/problems/walkers ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(gaitcycle_tests PRIVATE gaitcycle gaitcycle_walkers gaitcycle_cli_core GTest::gtest_main
  nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_definitions(gaitcycle_tests PRIVATE
  GAITCYCLE_CLI="$<TARGET_FILE:gaitcycle_cli>"
  GAITCYCLE_PROBLEMS="${PROJECT_SOURCE_DIR}/problems"
  GAITCYCLE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  GAITCYCLE_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(gaitcycle_tests gaitcycle_cli)
gaitcycle_set_warnings(gaitcycle_tests)
gtest_discover_tests(gaitcycle_tests DISCOVERY_TIMEOUT 60)

# Solvers called from several threads give the serial results bit for bit. A separate
# executable, so that scripts/tsan-check builds only this under ThreadSanitizer.
find_package(Threads REQUIRED)
add_executable(gaitcycle_thread_tests test_threads.cpp)
target_include_directories(gaitcycle_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitcycle_thread_tests PRIVATE gaitcycle gaitcycle_walkers
  GTest::gtest_main Threads::Threads)
gaitcycle_set_warnings(gaitcycle_thread_tests)
gtest_discover_tests(gaitcycle_thread_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threads)

# Install the build into a temporary prefix and build examples/ against it, with CMake's
# find_package and with pkg-config (needs the CLI and the install rules).
if(GAITCYCLE_INSTALL)
  add_test(NAME install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} $<CONFIG>)
  set_tests_properties(install PROPERTIES LABELS install TIMEOUT 600)
endif()

# API documentation: doxygen over include/ must be warning-free.
find_program(GAITCYCLE_DOXYGEN doxygen)
add_test(NAME docs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.sh
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/doc "${GAITCYCLE_DOXYGEN}")
set_tests_properties(docs PROPERTIES LABELS docs TIMEOUT 300)

# The README's pictures regenerate byte for byte (scripts/figures). Release only (label
# figures): the pictures are gnuplot's, and the sanitizer build tests the code drawing them.
add_test(NAME figures
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:gaitcycle_cli>)
set_tests_properties(figures PROPERTIES LABELS figures TIMEOUT 600)

# Every public header compiles on its own, first in its translation unit: it includes what
# it uses, and so also what it throws (errors.hpp). Built with the tests, so a header that
# leans on an earlier include fails the build, and with it CI.
file(GLOB_RECURSE gaitcycle_public_headers RELATIVE ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/include/gaitcycle/*.hpp)
set(gaitcycle_header_sources)
foreach(header IN LISTS gaitcycle_public_headers)
  string(MAKE_C_IDENTIFIER "${header}" name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${name}.cpp)
  file(GENERATE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
  list(APPEND gaitcycle_header_sources ${source})
endforeach()
add_library(gaitcycle_header_check OBJECT ${gaitcycle_header_sources})
target_link_libraries(gaitcycle_header_check PRIVATE gaitcycle)
add_dependencies(gaitcycle_tests gaitcycle_header_check)

# Headers that say they throw InvalidInput (or another gaitcycle error) include errors.hpp.
add_test(NAME header_includes_what_it_throws
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/header_throws_test.sh ${PROJECT_SOURCE_DIR}/include/gaitcycle)
