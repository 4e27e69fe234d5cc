find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_executable(perpgyro_cli
  main.cpp
  options.cpp
  output.cpp
  csv.cpp
  svg.cpp
  sweep.cpp
  params.cpp
  modes.cpp
  mode_svg.cpp)
set_target_properties(perpgyro_cli PROPERTIES OUTPUT_NAME perpgyro)
target_link_libraries(perpgyro_cli PRIVATE perpgyro::perpgyro Boost::program_options)
if(OpenMP_CXX_FOUND)
  target_link_libraries(perpgyro_cli PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_options(perpgyro_cli PRIVATE -Wall -Wextra)

install(TARGETS perpgyro_cli)
