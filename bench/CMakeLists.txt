find_package(benchmark REQUIRED)

add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE gaitcycle gaitcycle_walkers benchmark::benchmark Boost::boost)

add_executable(bench_fixed_point bench_fixed_point.cpp)
target_link_libraries(bench_fixed_point PRIVATE gaitcycle gaitcycle_walkers benchmark::benchmark)

add_executable(bench_gait_search bench_gait_search.cpp)
target_link_libraries(bench_gait_search PRIVATE gaitcycle gaitcycle_walkers benchmark::benchmark)

add_executable(bench_continuation bench_continuation.cpp)
target_link_libraries(bench_continuation PRIVATE gaitcycle gaitcycle_walkers benchmark::benchmark)

add_executable(bench_floor bench_floor.cpp)
target_link_libraries(bench_floor PRIVATE benchmark::benchmark Boost::boost)

add_executable(bench_basin bench_basin.cpp)
target_link_libraries(bench_basin PRIVATE gaitcycle gaitcycle_walkers benchmark::benchmark)

add_executable(bench_basin_memory bench_basin_memory.cpp)
target_link_libraries(bench_basin_memory PRIVATE gaitcycle gaitcycle_walkers benchmark::benchmark)

# Not a benchmark: the table behind IntegratorOptions::kToleranceScale (README, Integration).
add_executable(calibrate_tolerance calibrate_tolerance.cpp)
target_link_libraries(calibrate_tolerance PRIVATE Eigen3::Eigen Boost::boost)

# Not a benchmark: a preloadable wrapper that times Debian's MUMPS per call (README).
add_library(mumps_call_timer MODULE mumps_call_timer.cpp)
target_link_libraries(mumps_call_timer PRIVATE ${CMAKE_DL_LIBS})

# Every benchmark follows Google Benchmark's flags: one quick benchmark of each executable
# with --benchmark_format=json and --benchmark_out, both parsed (label bench).
if(GAITCYCLE_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter)
  set(_gaitcycle_bench_filters
    "bench_step=^(step/simplest|floor/dopri5_step/simplest)$=1"
    "bench_floor=^floor/dopri5_step/simplest$=0"
    "bench_fixed_point=^BM_NewtonFixedPointAndEigenvalues$=0"
    "bench_gait_search=^BM_FindAllGaits/algorithm:0/slope:0/threads:1/=0"
    "bench_continuation=^BM_ContinueLongGaitToPeriodDoubling/max_step_1e-5:200$=0"
    "bench_basin=^BM_BasinSlice/side:100/threads:1/=0")
  foreach(entry IN LISTS _gaitcycle_bench_filters)
    string(REPLACE "=" ";" entry "${entry}")
    list(GET entry 0 exe)
    list(GET entry 1 filter)
    list(GET entry 2 ratios)
    add_test(NAME bench.json.${exe}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/json_output_test.sh
              ${Python3_EXECUTABLE} $<TARGET_FILE:${exe}> "${filter}" ${ratios})
    set_tests_properties(bench.json.${exe} PROPERTIES LABELS bench TIMEOUT 600)
  endforeach()
endif()
