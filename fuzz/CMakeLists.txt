# One libFuzzer executable per fuzz/fuzz_<reader>.cpp, built only in the sanitized build
# (RAILVV_SANITIZE); `./railvv fuzz [TARGET] [--seconds S]` runs them on fuzz/corpus/<reader>/.
file(GLOB RAILVV_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(fuzz_source ${RAILVV_FUZZ_SOURCES})
  get_filename_component(fuzz_name ${fuzz_source} NAME_WE)
  add_executable(${fuzz_name} ${fuzz_source})
  target_compile_options(${fuzz_name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${fuzz_name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${fuzz_name} PRIVATE railvv_model railvv_references railvv_bench_core railvv_warnings)
endforeach()
