cmake_minimum_required(VERSION 3.16)
project(perpgyro VERSION 0.1.0
        DESCRIPTION "Eigenfrequencies of the perpendicular gyroscope (Madine & Colquitt 2024)"
        LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PERPGYRO_TOP_LEVEL ON)
else()
  set(PERPGYRO_TOP_LEVEL OFF)
endif()

option(PERPGYRO_BUILD_TESTS "Build the test suite" ${PERPGYRO_TOP_LEVEL})
option(PERPGYRO_BUILD_CLI "Build the perpgyro command-line tool" ${PERPGYRO_TOP_LEVEL})
option(PERPGYRO_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ${PERPGYRO_TOP_LEVEL})
option(PERPGYRO_WERROR "Make warnings errors in the project's own targets (CI sets it)" OFF)
# The Python package (src/python): on by default where pybind11, the Python headers and NumPy
# are found.
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module QUIET)
set(PERPGYRO_PYTHON_AVAILABLE OFF)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(pybind11_FOUND AND NOT numpy_missing)
    set(PERPGYRO_PYTHON_AVAILABLE ON)
  endif()
endif()
option(PERPGYRO_BUILD_PYTHON "Build the Python package (needs pybind11, Python headers, NumPy)"
       ${PERPGYRO_PYTHON_AVAILABLE})
option(PERPGYRO_FUZZ "Build the libFuzzer targets (clang only; see tests/fuzz)" OFF)

if(PERPGYRO_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Boost.Math's headers (analysis/crossings.hpp); the CLI adds Boost.Program_options.
find_package(Boost 1.74 REQUIRED)

# The one version source: project(VERSION) above.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/perpgyro/version.hpp @ONLY)

add_library(perpgyro INTERFACE)
add_library(perpgyro::perpgyro ALIAS perpgyro)
target_include_directories(perpgyro INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(perpgyro INTERFACE Eigen3::Eigen Boost::headers)
target_compile_features(perpgyro INTERFACE cxx_std_17)

# Tests, CLI and benchmarks use OpenMP for the parallel sweep when the compiler has it;
# the library itself does not require it (serial without).
find_package(OpenMP COMPONENTS CXX)

# Warnings for the project's own targets (tests, CLI, benchmarks). Eigen and Boost come in as
# system includes, so only our code is held to them.
function(perpgyro_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # GCC 12 reports -Wmaybe-uninitialized inside Eigen's long double LLT and inverse once
    # they are inlined into our code (a false positive the system-header rule cannot catch):
    # it stays a warning.
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                           $<$<BOOL:${PERPGYRO_WERROR}>:-Werror>
                           $<$<AND:$<BOOL:${PERPGYRO_WERROR}>,$<CXX_COMPILER_ID:GNU>>:-Wno-error=maybe-uninitialized>)
  endif()
endfunction()

# perpgyro::compiled: the common instantiations (double precision, every model), compiled once
# (src/instances). Its users get PERPGYRO_EXTERN_TEMPLATES, which declares them `extern`, so
# that they link them instead of instantiating them in every file: the project's own targets,
# and consumers that want a fast compile. perpgyro::perpgyro stays header-only.
add_library(perpgyro_compiled STATIC
  src/instances/linalg_real.cpp
  src/instances/linalg_complex.cpp
  src/instances/reference.cpp
  src/instances/critical.cpp
  src/instances/sensitivity.cpp
  src/instances/setup.cpp
  src/instances/assembly.cpp
  src/instances/modes.cpp
  src/instances/linalg_other.cpp
  src/instances/solvers.cpp
  src/instances/massive.cpp
  src/instances/massive_analysis.cpp)
add_library(perpgyro::compiled ALIAS perpgyro_compiled)
set_target_properties(perpgyro_compiled PROPERTIES EXPORT_NAME compiled
                      OUTPUT_NAME perpgyro_compiled POSITION_INDEPENDENT_CODE ON)
target_link_libraries(perpgyro_compiled PUBLIC perpgyro)
target_compile_definitions(perpgyro_compiled PUBLIC PERPGYRO_EXTERN_TEMPLATES)
perpgyro_warnings(perpgyro_compiled)
# The rectangular plate's independent least-squares solves run side by side with OpenMP
# (plate/stiffness.hpp); its users then link the OpenMP runtime too (perpgyroConfig finds it).
set(PERPGYRO_COMPILED_OPENMP OFF)
if(OpenMP_CXX_FOUND)
  target_link_libraries(perpgyro_compiled PRIVATE OpenMP::OpenMP_CXX)
  set(PERPGYRO_COMPILED_OPENMP ON)
endif()
# Extra options for the three files that only instantiate Eigen's decompositions through
# solve/linalg.hpp. The sanitized build (.ci/sanitize) compiles them without instrumentation,
# which halves their cost: the code in them is Eigen's, and what it is given comes from
# instrumented code.
set(PERPGYRO_LINALG_OPTIONS "" CACHE STRING
    "Extra compile options for src/instances/linalg_*.cpp (a ;-list)")
if(PERPGYRO_LINALG_OPTIONS)
  set_source_files_properties(src/instances/linalg_real.cpp src/instances/linalg_complex.cpp
                              src/instances/linalg_other.cpp
                              PROPERTIES COMPILE_OPTIONS "${PERPGYRO_LINALG_OPTIONS}")
endif()

if(PERPGYRO_BUILD_CLI)
  add_subdirectory(src/cli)
endif()
if(PERPGYRO_BUILD_PYTHON)
  if(NOT PERPGYRO_PYTHON_AVAILABLE)
    message(FATAL_ERROR "PERPGYRO_BUILD_PYTHON needs pybind11 (pybind11-dev), the Python headers "
                        "(python3-dev) and NumPy (python3-numpy) for ${Python3_EXECUTABLE}")
  endif()
  if(NOT PERPGYRO_BUILD_CLI)
    add_subdirectory(src/cli)  # the CSV layout and the parameter checks come from there
  endif()
  add_subdirectory(src/python)
endif()
if(PERPGYRO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PERPGYRO_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installation and the exported package
include(CMakePackageConfigHelpers)
set(PERPGYRO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/perpgyro)
install(TARGETS perpgyro perpgyro_compiled EXPORT perpgyroTargets)
install(DIRECTORY include/perpgyro DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/perpgyro/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/perpgyro)
install(EXPORT perpgyroTargets NAMESPACE perpgyro:: DESTINATION ${PERPGYRO_CMAKE_DIR})
configure_package_config_file(cmake/perpgyroConfig.cmake.in
  ${PROJECT_BINARY_DIR}/perpgyroConfig.cmake INSTALL_DESTINATION ${PERPGYRO_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/perpgyroConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/perpgyroConfig.cmake
              ${PROJECT_BINARY_DIR}/perpgyroConfigVersion.cmake
        DESTINATION ${PERPGYRO_CMAKE_DIR})
