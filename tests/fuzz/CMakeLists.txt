# Fuzz targets (see tests/README.md). With PERPGYRO_FUZZ (clang): libFuzzer executables with
# AddressSanitizer and UndefinedBehaviorSanitizer, for the long offline runs. Otherwise (any
# compiler): the same targets with a replay main(), run over the stored corpus as CTest tests.
set(fuzz_targets fuzz_cli fuzz_solver)
foreach(target IN LISTS fuzz_targets)
  if(PERPGYRO_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target}_replay ${target}.cpp replay_main.cpp)
    string(REPLACE "fuzz_" "" what ${target})
    add_test(NAME fuzz.${what}.corpus
             COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus_${what})
    set(target ${target}_replay)
    # A few hundred inputs: -O1 runs them in seconds and halves the compile time of -O3.
    target_compile_options(${target} PRIVATE -O1)
  endif()
  perpgyro_warnings(${target})
  if(target MATCHES "cli")
    target_link_libraries(${target} PRIVATE perpgyro_cli_core)
  elseif(PERPGYRO_FUZZ)
    # header-only, as a user's build sees the library
    target_link_libraries(${target} PRIVATE perpgyro::perpgyro)
  else()
    target_link_libraries(${target} PRIVATE perpgyro::compiled)
  endif()
endforeach()
