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
