# libFuzzer targets (clang, -DSAMPLEMAP_BUILD_FUZZ=ON); scripts/fuzz builds and runs them.
foreach(target carmen_fuzz mrpt_log_fuzz samplemap_file_fuzz options_fuzz pipeline_fuzz
               point_file_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE samplemap::samplemap samplemap_internal_headers)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  samplemap_warnings(${target})
endforeach()
