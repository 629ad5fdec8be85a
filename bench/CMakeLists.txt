# Benchmarks against peers; built with -DSAMPLEMAP_BUILD_BENCH=ON and run by bench/run, never
# in CI (these machines are shared, so only ratios within one run mean anything).
find_package(benchmark REQUIRED)

function(samplemap_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE samplemap::samplemap samplemap_internal_headers
                        benchmark::benchmark)
  samplemap_warnings(${name})
endfunction()

samplemap_benchmark(reading_bench)
samplemap_benchmark(reducers_bench)
samplemap_benchmark(likelihood_bench)
samplemap_benchmark(kmeans_bench)
samplemap_benchmark(fuzzy_kmeans_bench)
samplemap_benchmark(scan_likelihood_bench)
samplemap_benchmark(icp_matching_bench)
find_package(octomap REQUIRED)
target_include_directories(reducers_bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(reducers_bench PRIVATE ${OCTOMAP_LIBRARIES})

# The raw points the peers read, and PCL's down-samplers (bench/peers installs libpcl-dev).
add_executable(annealing_bench annealing_bench.cpp)
target_link_libraries(annealing_bench PRIVATE samplemap::samplemap samplemap_internal_headers)
samplemap_warnings(annealing_bench)
# Fuzzy k-means on one large building, plain and lazy, next to k-means (CPU seconds).
add_executable(fuzzy_building_bench fuzzy_building_bench.cpp)
target_link_libraries(fuzzy_building_bench PRIVATE samplemap::samplemap samplemap_internal_headers)
samplemap_warnings(fuzzy_building_bench)
# Every reducer and optimiser at 10⁶ and 10⁷ samples (intel tiled), time and peak memory per step.
add_executable(scale_bench scale_bench.cpp)
target_link_libraries(scale_bench PRIVATE samplemap::samplemap samplemap_internal_headers)
samplemap_warnings(scale_bench)
add_executable(thesis_tables thesis_tables.cpp)
target_link_libraries(thesis_tables PRIVATE samplemap::samplemap)
samplemap_warnings(thesis_tables)
add_executable(dump_samples dump_samples.cpp)
target_link_libraries(dump_samples PRIVATE samplemap::samplemap samplemap_internal_headers)
find_package(PCL QUIET COMPONENTS common filters)
if(PCL_FOUND)
  add_executable(pcl_bench pcl_bench.cpp)
  target_include_directories(pcl_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(pcl_bench PRIVATE ${PCL_LIBRARIES})
endif()

# The inputs of bench/localisation_experiment (MRPT's pf-localization on four logs).
add_executable(localisation_data localisation_data.cpp)
target_link_libraries(localisation_data PRIVATE samplemap::samplemap samplemap_internal_headers)
samplemap_warnings(localisation_data)
add_executable(localisation_model_bytes localisation_model_bytes.cpp)
target_link_libraries(localisation_model_bytes PRIVATE samplemap::samplemap)
samplemap_warnings(localisation_model_bytes)
add_executable(localisation_profile localisation_profile.cpp)
target_link_libraries(localisation_profile PRIVATE samplemap::samplemap samplemap_internal_headers)
samplemap_warnings(localisation_profile)

# PointGrid next to nanoflann's and FLANN's k-d trees, checked to agree before it is timed. Both
# are header libraries used here only (scripts/setup installs them); the library links neither.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)  # FLANN's headers call it (Debian 12 builds it with lz4)
samplemap_benchmark(spatial_index_bench)
target_include_directories(spatial_index_bench SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR}
                                                              ${FLANN_INCLUDE_DIR})
target_link_libraries(spatial_index_bench PRIVATE ${LZ4_LIBRARY})

# The free space's tiles next to run-length rows: bytes and point-query time on real logs.
add_executable(free_space_bench free_space_bench.cpp)
target_link_libraries(free_space_bench PRIVATE samplemap::samplemap samplemap_internal_headers)
samplemap_warnings(free_space_bench)

# Kidnapped-robot trials (bench/global_localisation): the sample map next to MRPT's 5 cm grid,
# from a uniform start over each map's free space, on bench/localisation_data's inputs.
add_executable(global_localisation global_localisation.cpp)
target_link_libraries(global_localisation PRIVATE samplemap::samplemap samplemap_internal_headers
                      mrpt::slam)
samplemap_warnings(global_localisation)

# A trajectory's occupied area in MRPT's occupancy grid beside the corrected poses' (the
# counting model's figure of score-poses, by MRPT's own inverse sensor model).
add_executable(slam_area_grid slam_area_grid.cpp)
target_link_libraries(slam_area_grid PRIVATE samplemap::samplemap samplemap_internal_headers)
samplemap_warnings(slam_area_grid)
