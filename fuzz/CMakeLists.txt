# libFuzzer targets (clang, -DSAMPLEMAP_BUILD_FUZZ=ON); scripts/fuzz builds and runs them.
foreach(target carmen_fuzz mrpt_log_fuzz samplemap_file_fuzz options_fuzz pipeline_fuzz)
  add_executable(${target} ${target}.cpp)
endforeach()
# One target per point-map format, so that each format's reader gets the fuzzer's whole time.
foreach(format ply pcd txt)
  add_executable(${format}_file_fuzz map_points_fuzz.cpp)
  target_compile_definitions(${format}_file_fuzz PRIVATE SAMPLEMAP_FUZZ_MAP_NAME="fuzz.${format}")
endforeach()
foreach(target carmen_fuzz mrpt_log_fuzz samplemap_file_fuzz options_fuzz pipeline_fuzz
               ply_file_fuzz pcd_file_fuzz txt_file_fuzz)
  target_link_libraries(${target} PRIVATE samplemap::samplemap samplemap_internal_headers)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  samplemap_warnings(${target})
endforeach()
