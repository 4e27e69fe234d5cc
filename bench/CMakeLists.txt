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

# the cost of one CSV number, the tool's route against std::to_chars (bench/README.md)
if(TARGET perpgyro_cli_core)
  add_executable(csv_format csv_format.cpp)
  target_link_libraries(csv_format PRIVATE perpgyro_cli_core)
  perpgyro_warnings(csv_format)
endif()

# the least the certificate of the beams with mass costs per swept point (bench/README.md)
add_executable(massive_floor massive_floor.cpp)
target_link_libraries(massive_floor PRIVATE perpgyro::compiled)
perpgyro_warnings(massive_floor)
