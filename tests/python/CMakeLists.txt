# The Python package's tests (pytest), one CTest test per file, and the examples as smoke tests.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_missing
                OUTPUT_QUIET ERROR_QUIET)
if(pytest_missing)
  message(WARNING "pytest (python3-pytest) is missing for ${Python3_EXECUTABLE}: "
                  "the Python package's tests are not registered")
  return()
endif()

set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}"
        "PERPGYRO_BUILD_DIR=${PROJECT_BINARY_DIR}" "MPLBACKEND=Agg"
        "OMP_NUM_THREADS=2" "PYTHONDONTWRITEBYTECODE=1")
if(PERPGYRO_BUILD_CLI)
  list(APPEND env "PERPGYRO_CLI=$<TARGET_FILE:perpgyro_cli>")
endif()

file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test IN LISTS tests)
  get_filename_component(name ${test} NAME_WE)
  string(REPLACE "test_" "" name ${name})
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${env}" SKIP_RETURN_CODE 5)
endforeach()

# The examples, as a user runs them (small sizes through their command-line arguments).
set(examples
  "campbell_figure3.py --out ${CMAKE_CURRENT_BINARY_DIR}/figure3.png"
  "parameter_study.py --values 5"
  "tolerance_study.py --sets 200 --workers 2")
foreach(example IN LISTS examples)
  separate_arguments(args UNIX_COMMAND ${example})
  list(POP_FRONT args script)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME python.example.${name}
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/${script} ${args}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.example.${name} PROPERTIES ENVIRONMENT "${env}")
endforeach()
