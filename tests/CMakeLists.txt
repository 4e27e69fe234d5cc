find_package(Catch2 2 REQUIRED)
find_package(Boost 1.74 REQUIRED)
include(Catch)

# main.cpp: the Catch2 main; support/small_systems.cpp: the solver at 3 and 4 DOFs, once;
# support/eigen_reference.cpp: the reference eigenproblems of the tests, once;
# support/mp50_linalg.cpp: the 50-digit decompositions of the reference checks, once;
# support/mp_massive.cpp: the solver of the beams with mass in 50 digits, once.
add_library(perpgyro_test_main STATIC main.cpp support/small_systems.cpp
            support/eigen_reference.cpp support/mp50_linalg.cpp support/mp_massive.cpp)
target_link_libraries(perpgyro_test_main PUBLIC Catch2::Catch2 perpgyro::compiled Boost::headers)
perpgyro_warnings(perpgyro_test_main)
# Catch2's main computes nothing: unoptimised, it compiles in a third of the time.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -O0)
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(perpgyro_test_main PUBLIC OpenMP::OpenMP_CXX)
endif()

# One test executable per library header: tests/test_<header>.cpp
file(GLOB PERPGYRO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS PERPGYRO_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE perpgyro_test_main)
  if(name STREQUAL "test_properties")  # 50-digit reference that arbitrates disagreements
    target_sources(${name} PRIVATE support/mp_reference.cpp)
    target_link_libraries(${name} PRIVATE Boost::headers)
  endif()
  if(name STREQUAL "test_plate_field")  # 100-digit closed form of the plate's shapes
    target_link_libraries(${name} PRIVATE Boost::headers)
  endif()
  perpgyro_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endforeach()

# The installed package must be usable through find_package(perpgyro).
add_test(NAME cmake_import
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_import_work
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cmake_import
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_import/run.cmake)
# The longest test (it compiles two consumers): started first, so that it is not the tail.
set_tests_properties(cmake_import PROPERTIES COST 1000)

if(PERPGYRO_BUILD_CLI)
  add_subdirectory(fuzz)
endif()

if(PERPGYRO_BUILD_CLI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

if(PERPGYRO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Every document a comment cites exists, with the cited section.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME doc_citations
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_citations.py
                   ${PROJECT_SOURCE_DIR})
endif()
