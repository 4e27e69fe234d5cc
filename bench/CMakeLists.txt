find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(WARNING "Google Benchmark not found: the benchmarks are not built "
                  "(Debian: libbenchmark-dev)")
  return()
endif()

add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE perpgyro::perpgyro benchmark::benchmark)
if(OpenMP_CXX_FOUND)
  target_link_libraries(bench_solver PRIVATE OpenMP::OpenMP_CXX)
endif()
