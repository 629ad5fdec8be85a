# Benchmarks against peers; built with -DSAMPLEMAP_BUILD_BENCH=ON and run by bench/run, never
# in CI (these machines are shared, so only ratios within one run mean anything).
find_package(benchmark REQUIRED)

function(samplemap_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE samplemap::samplemap benchmark::benchmark)
  samplemap_warnings(${name})
endfunction()

samplemap_benchmark(reading_bench)
samplemap_benchmark(reducers_bench)
find_package(octomap REQUIRED)
target_include_directories(reducers_bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(reducers_bench PRIVATE ${OCTOMAP_LIBRARIES})
