find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

# The parsing, CSV and output-file layer as a library of its own, so that the fuzz targets
# (tests/fuzz) drive exactly the code the tool runs.
add_library(perpgyro_cli_core STATIC
  options.cpp
  output.cpp
  render.cpp
  csv.cpp
  shortest.cpp)
target_include_directories(perpgyro_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(perpgyro_cli_core PUBLIC perpgyro::compiled Boost::program_options)

# --plot FILE.png / FILE.pdf: the SVG rendered by librsvg and cairo (librsvg2-dev,
# libcairo2-dev); without them the tool writes SVG only and says so when asked for more.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PERPGYRO_RSVG QUIET IMPORTED_TARGET librsvg-2.0 cairo-png cairo-pdf)
endif()
if(PERPGYRO_RSVG_FOUND)
  # Not linked: render.cpp loads librsvg (and through it cairo and glib) when a PNG or PDF is
  # drawn, by its soname, so that runs drawing none do not load some 40 libraries at start-up.
  find_library(PERPGYRO_RSVG_LIBRARY rsvg-2 HINTS ${PERPGYRO_RSVG_LIBRARY_DIRS})
  get_filename_component(rsvg_real "${PERPGYRO_RSVG_LIBRARY}" REALPATH)
  get_filename_component(rsvg_name "${rsvg_real}" NAME)
  string(REGEX REPLACE "^(.*\\.so\\.[0-9]+).*$" "\\1" rsvg_soname "${rsvg_name}")
  target_include_directories(perpgyro_cli_core SYSTEM PRIVATE ${PERPGYRO_RSVG_INCLUDE_DIRS})
  target_link_libraries(perpgyro_cli_core PRIVATE ${CMAKE_DL_LIBS})
  set_source_files_properties(render.cpp PROPERTIES COMPILE_DEFINITIONS
                              "PERPGYRO_HAVE_RSVG;PERPGYRO_RSVG_SONAME=\"${rsvg_soname}\"")
  message(STATUS "PNG and PDF plots: ${rsvg_soname}, loaded when first used")
else()
  message(STATUS "librsvg and cairo not found (librsvg2-dev, libcairo2-dev): --plot writes SVG only")
endif()
# PIC: the Python extension links it too (Sweep.to_csv, the parameter checks).
set_target_properties(perpgyro_cli_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The tool's light sources share their headers: compiled as unity files (render.cpp, which
# has definitions of its own, stays apart) they take about half the compile time. The static
# checks (.ci/clang-tidy) read the same unity files, which parse the headers once, not 19 times.
option(PERPGYRO_UNITY_CLI "Compile the tool's sources as unity files" ON)
if(PERPGYRO_UNITY_CLI)
  set_target_properties(perpgyro_cli_core PROPERTIES UNITY_BUILD ON)
endif()
perpgyro_warnings(perpgyro_cli_core)
if(NOT PERPGYRO_BUILD_CLI)
  return()  # only the core, for the Python package
endif()

add_executable(perpgyro_cli
  main.cpp
  commands.cpp
  svg_doc.cpp
  svg.cpp
  sweep_loop.cpp
  sweep.cpp
  params.cpp
  campbell.cpp
  critical.cpp
  asymptotes.cpp
  refine.cpp
  map.cpp
  heatmap.cpp
  modes.cpp
  mode_svg.cpp
  meta.cpp
  manual.cpp
  plot.cpp)
set_target_properties(perpgyro_cli PROPERTIES OUTPUT_NAME perpgyro)
# two unity files of 9 sources: about half the compile time of the 18 apart
if(PERPGYRO_UNITY_CLI)
  set_target_properties(perpgyro_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 9)
endif()
# the sweep's worker threads (sweep_loop.hpp)
find_package(Threads REQUIRED)
target_link_libraries(perpgyro_cli PRIVATE perpgyro_cli_core Threads::Threads)
if(OpenMP_CXX_FOUND)
  target_link_libraries(perpgyro_cli PRIVATE OpenMP::OpenMP_CXX)
endif()
perpgyro_warnings(perpgyro_cli)

install(TARGETS perpgyro_cli)

# The man page and the bash completion, written by the tool itself from its option tables.
set(perpgyro_man ${CMAKE_CURRENT_BINARY_DIR}/perpgyro.1)
set(perpgyro_completion ${CMAKE_CURRENT_BINARY_DIR}/perpgyro.bash)
add_custom_command(OUTPUT ${perpgyro_man} ${perpgyro_completion}
  COMMAND perpgyro_cli --man > ${perpgyro_man}
  COMMAND perpgyro_cli --bash-completion > ${perpgyro_completion}
  DEPENDS perpgyro_cli
  COMMENT "Writing perpgyro.1 and perpgyro.bash")
add_custom_target(perpgyro_manual ALL DEPENDS ${perpgyro_man} ${perpgyro_completion})
install(FILES ${perpgyro_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${perpgyro_completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME perpgyro)
