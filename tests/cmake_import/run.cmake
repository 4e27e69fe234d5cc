# Installs the package into a temporary prefix, checks that its config declares every
# dependency its headers include, then configures, builds and runs a consumer project that
# finds it with find_package(perpgyro), once header-only and once with perpgyro::compiled.
# Each step's output is captured and repeated in its failure message, so that the reason is
# the last thing the test prints.
file(REMOVE_RECURSE ${WORK_DIR})

# run(<what> COMMAND ...): runs the command; on failure stops with its exit status and output.
function(run what)
  execute_process(${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(rc)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
set(prefix ${WORK_DIR}/prefix)
run(install COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})

# Every library the installed headers include (an include path with a folder, other than
# perpgyro's own) must be a find_dependency of the config and a link of the target.
file(GLOB_RECURSE headers ${prefix}/include/perpgyro/*.hpp)
set(found "")
foreach(h IN LISTS headers)
  file(STRINGS ${h} lines REGEX "^#include <[^>]+/")
  foreach(l IN LISTS lines)
    string(REGEX REPLACE "^#include <([^/>]+)/.*" "\\1" top "${l}")
    if(NOT top STREQUAL "perpgyro")
      list(APPEND found ${top})
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES found)
file(GLOB_RECURSE config ${prefix}/*/perpgyroConfig.cmake)
file(GLOB_RECURSE targets ${prefix}/*/perpgyroTargets.cmake)
if(NOT config OR NOT targets)
  message(FATAL_ERROR "installed package lacks perpgyroConfig.cmake or perpgyroTargets.cmake")
endif()
file(READ ${config} config_text)
file(READ ${targets} targets_text)
foreach(top IN LISTS found)
  if(top STREQUAL "Eigen")
    set(package Eigen3)
    set(target Eigen3::Eigen)
  elseif(top STREQUAL "boost")
    set(package Boost)
    set(target Boost::headers)
  else()
    message(FATAL_ERROR "the installed headers include <${top}/...>, a dependency this test "
                        "does not know: declare it in the config and add it here")
  endif()
  if(NOT config_text MATCHES "find_dependency\\(${package}[ )]")
    message(FATAL_ERROR "the headers include <${top}/...> but the config has no "
                        "find_dependency(${package})")
  endif()
  if(NOT targets_text MATCHES "${target}")
    message(FATAL_ERROR "the headers include <${top}/...> but perpgyro::perpgyro does not "
                        "link ${target}")
  endif()
  message(STATUS "dependency <${top}/...>: find_dependency(${package}), links ${target}")
endforeach()
if(NOT found MATCHES "Eigen")
  message(FATAL_ERROR "no Eigen include found in the installed headers: the scan is broken")
endif()

run("consumer configure" COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build
                                 -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run("consumer build" COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
foreach(consumer consumer_header_only consumer_compiled)
  run("${consumer} run" COMMAND ${WORK_DIR}/build/${consumer})
  message(STATUS "${consumer}:\n${out}")
endforeach()
