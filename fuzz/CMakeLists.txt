# Fuzz targets: with GAITCYCLE_FUZZ (clang only) the libFuzzer executables that
# scripts/fuzz runs; with the tests, replay executables (any compiler) and a ctest that runs
# every seed and every input a fuzz run found (fuzz/regressions/) through each target.
set(GAITCYCLE_FUZZ_TARGETS fuzz_problem_file fuzz_walker_step fuzz_plot_input)
# What each target links besides the library and the walkers: plot_input reads the CLI's files.
set(GAITCYCLE_FUZZ_LINK_fuzz_plot_input gaitcycle_cli_core)

if(GAITCYCLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAITCYCLE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  foreach(target ${GAITCYCLE_FUZZ_TARGETS})
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE gaitcycle gaitcycle_walkers ${GAITCYCLE_FUZZ_LINK_${target}})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(GAITCYCLE_BUILD_TESTS AND NOT GAITCYCLE_FUZZ)
  foreach(target ${GAITCYCLE_FUZZ_TARGETS})
    add_executable(${target}_replay replay_main.cpp ${target}.cpp)
    target_link_libraries(${target}_replay PRIVATE gaitcycle gaitcycle_walkers ${GAITCYCLE_FUZZ_LINK_${target}})
    gaitcycle_set_warnings(${target}_replay)
  endforeach()
  add_test(NAME fuzz_regressions_problem_file
    COMMAND fuzz_problem_file_replay ${PROJECT_SOURCE_DIR}/problems
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/problem_file ${CMAKE_CURRENT_SOURCE_DIR}/regressions/problem_file)
  add_test(NAME fuzz_regressions_walker_step
    COMMAND fuzz_walker_step_replay
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/walker_step ${CMAKE_CURRENT_SOURCE_DIR}/regressions/walker_step)
  add_test(NAME fuzz_regressions_plot_input
    COMMAND fuzz_plot_input_replay
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/plot_input ${CMAKE_CURRENT_SOURCE_DIR}/regressions/plot_input)
  set_tests_properties(fuzz_regressions_problem_file fuzz_regressions_walker_step fuzz_regressions_plot_input
    PROPERTIES LABELS fuzz)
endif()
