# The Python package: the extension perpgyro._core (core.cpp) and the pure-Python modules,
# laid out as an importable package in the build tree (PYTHONPATH=<build>/python) and installed
# into the interpreter's site-packages under the install prefix (component `python`).
pybind11_add_module(perpgyro_python MODULE NO_EXTRAS core.cpp)
set(PERPGYRO_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/perpgyro)
set_target_properties(perpgyro_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PERPGYRO_PYTHON_DIR})
target_link_libraries(perpgyro_python PRIVATE perpgyro_cli_core)
if(OpenMP_CXX_FOUND)
  target_link_libraries(perpgyro_python PRIVATE OpenMP::OpenMP_CXX)
endif()
perpgyro_warnings(perpgyro_python)
# The extension converts arguments and results around calls into perpgyro::compiled (built
# -O3); -O1 compiles it in about half the time. No optimisation level changes a result here
# (no fast-math, no contraction), which the bit-for-bit tests against the tool confirm.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(perpgyro_python PRIVATE -O1)
endif()

set(PERPGYRO_PYTHON_SOURCES __init__.py _sweep.py _study.py plot.py)
foreach(f IN LISTS PERPGYRO_PYTHON_SOURCES)
  configure_file(perpgyro/${f} ${PERPGYRO_PYTHON_DIR}/${f} COPYONLY)
endforeach()

# `cmake --install` (component python) puts the package under the install prefix, given at
# install time too (--prefix), where its interpreter looks: site_dir.py, unless set here.
set(PERPGYRO_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where the Python package is installed, relative to the install prefix (empty: found)")
list(TRANSFORM PERPGYRO_PYTHON_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/perpgyro/)
install(CODE "
  set(rel \"${PERPGYRO_PYTHON_INSTALL_DIR}\")
  if(NOT rel)
    execute_process(COMMAND \"${Python3_EXECUTABLE}\" \"${CMAKE_CURRENT_SOURCE_DIR}/site_dir.py\"
                            \"\${CMAKE_INSTALL_PREFIX}\" OUTPUT_VARIABLE rel COMMAND_ERROR_IS_FATAL ANY)
  endif()
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${rel}/perpgyro\" TYPE FILE
       FILES ${PERPGYRO_PYTHON_SOURCES})
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${rel}/perpgyro\" TYPE MODULE
       FILES \"$<TARGET_FILE:perpgyro_python>\")
" COMPONENT python)
