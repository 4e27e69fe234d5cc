find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(WARNING "Google Benchmark not found: the benchmarks are not built "
                  "(Debian: libbenchmark-dev)")
  return()
endif()

add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE perpgyro::compiled benchmark::benchmark)
perpgyro_warnings(bench_solver)
# Functions start on 64-byte lines: otherwise a benchmark added elsewhere in the file moves
# the swept point's inlined loop and its time by 6% (0.245 against 0.261 µs, same library).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(bench_solver PRIVATE -falign-functions=64)
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(bench_solver PRIVATE OpenMP::OpenMP_CXX)
endif()

# prints the tip stiffness for the NumPy peer (bench/peer_numpy.py, bench/compare_peer.sh)
add_executable(tip_stiffness tip_stiffness.cpp)
target_link_libraries(tip_stiffness PRIVATE perpgyro::compiled)
perpgyro_warnings(tip_stiffness)

# the C++ sweep a Python call makes, for bench/python.py
add_executable(sweep_baseline sweep_baseline.cpp)
target_link_libraries(sweep_baseline PRIVATE perpgyro::compiled)
perpgyro_warnings(sweep_baseline)
if(OpenMP_CXX_FOUND)
  target_link_libraries(sweep_baseline PRIVATE OpenMP::OpenMP_CXX)
endif()
