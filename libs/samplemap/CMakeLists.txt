# samplemap::core — the algorithms, MRPT-free (Eigen, zlib, libbz2), grouped by concern as the thesis
#   is: io, geometry, evaluation (Ch. 2), reducers (Ch. 3), optimisers (Ch. 4), learning (the
#   one pipeline and its options), localisation.
# samplemap::output — pictures and charts of maps, drawn with cairo (PNG, SVG, PDF); cairo
#   stays out of its headers, so users do not need it to build.
# samplemap::samplemap — the MRPT side (readers of MRPT files, the metric map); a shared library
#   because MRPT's class registration runs when the library is loaded.
# A shared library of the project: samplemap::<export_name>, installed and exported.
function(samplemap_library target export_name output_name)
  add_library(${target} SHARED ${ARGN})
  add_library(samplemap::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output_name} EXPORT_NAME ${export_name}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_17)
  samplemap_warnings(${target})
endfunction()

set(core_sources
  src/io/bzip2.cpp
  src/io/carmen_pose_source.cpp
  src/io/carmen_reader.cpp
  src/io/file_reader.cpp
  src/io/gzip.cpp
  src/io/log_format.cpp
  src/io/log_reader.cpp
  src/io/map_file.cpp
  src/io/number_text.cpp
  src/io/output_files.cpp
  src/io/point_file_reader.cpp
  src/io/point_file_writer.cpp
  src/io/scan_checks.cpp
  src/io/stream_decoder.cpp
  src/io/trajectory_file.cpp
  src/freespace/free_space.cpp
  src/freespace/space_queries.cpp
  src/geometry/cell_groups.cpp
  src/geometry/distinct_points.cpp
  src/geometry/point_grid.cpp
  src/geometry/projection.cpp
  src/evaluation/box_kernel.cpp
  src/evaluation/dataset_stats.cpp
  src/evaluation/likelihood.cpp
  src/evaluation/memory.cpp
  src/evaluation/mixture_neighbourhood.cpp
  src/evaluation/model_size.cpp
  src/evaluation/occupied_area.cpp
  src/evaluation/relation_error.cpp
  src/evaluation/scan_consistency.cpp
  src/evaluation/squared_error.cpp
  src/reducers/farthest_point_sampling.cpp
  src/reducers/grid_sampling.cpp
  src/reducers/incremental_clustering.cpp
  src/reducers/occupancy_grid_sampling.cpp
  src/reducers/reduce.cpp
  src/reducers/size_targeting.cpp
  src/optimisers/fuzzy_kmeans.cpp
  src/optimisers/kmeans.cpp
  src/optimisers/optimise.cpp
  src/optimisers/simulated_annealing.cpp
  src/optimisers/snapping.cpp
  src/learning/learn.cpp
  src/learning/learning_options.cpp
  src/learning/stage_options.cpp
  src/localisation/raw_odometry.cpp
  src/localisation/scan_likelihood.cpp)
# The E-step's kernel also in AVX2 and AVX-512 (evaluation/box_kernel.h), chosen at run time;
# without fused multiply-adds, so every kernel rounds as the portable one.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  list(APPEND core_sources src/evaluation/box_kernel_avx2.cpp src/evaluation/box_kernel_avx512.cpp)
  set_source_files_properties(src/evaluation/box_kernel_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")
  set_source_files_properties(src/evaluation/box_kernel_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mno-fma;-ffp-contract=off")
  set_source_files_properties(src/evaluation/box_kernel.cpp PROPERTIES
    COMPILE_DEFINITIONS SAMPLEMAP_WIDE_KERNELS)
endif()
samplemap_library(samplemap_core core samplemap-core ${core_sources})
# samplemap/version.h, generated: the project's version for the headers' users.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/samplemap/version.h @ONLY)
target_include_directories(samplemap_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(samplemap_core PUBLIC Eigen3::Eigen PRIVATE ZLIB::ZLIB BZip2::BZip2 OpenMP::OpenMP_CXX
  PkgConfig::LBFGS)

set(output_sources
  src/output/canvas.cpp
  src/output/line_chart.cpp
  src/output/map_picture.cpp)
samplemap_library(samplemap_output output samplemap-output ${output_sources})
target_link_libraries(samplemap_output PUBLIC samplemap_core PRIVATE PkgConfig::CAIRO)

set(mrpt_sources
  src/mrpt/CSampleBasedMap.cpp
  src/mrpt/CSampleBasedMap_files.cpp
  src/mrpt/CSampleBasedMap_options.cpp
  src/mrpt/isolated_decoding.cpp
  src/mrpt/log_reader.cpp
  src/mrpt/occupancy_grid.cpp
  src/mrpt/odometry_rawlog.cpp
  src/mrpt/pose_graph.cpp
  src/mrpt/scan_alignment.cpp
  src/mrpt/slam_alignment.cpp
  src/mrpt/scene_export.cpp
  src/mrpt/scan_conversion.cpp)
samplemap_library(samplemap_mrpt samplemap samplemap ${mrpt_sources})
target_link_libraries(samplemap_mrpt PUBLIC samplemap_core mrpt::obs mrpt::maps
  PRIVATE samplemap_output mrpt::slam mrpt::graphslam ZLIB::ZLIB)
# MRPT finds CSampleBasedMap through registration that runs when the library loads; a consumer
# that only uses MRPT's generic API names no symbol of it, and a linker run with --as-needed
# (Ubuntu's default) drops it. This source, compiled into every consumer, calls
# registerClasses() and so names the library. Chosen over an INTERFACE -Wl,--no-as-needed: a
# link option cannot be scoped to one library on CMake's link line (it would switch
# --as-needed off for every library after it) and is specific to GNU-style linkers.
target_sources(samplemap_mrpt INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/interface/keep_samplemap_linked.cpp>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/samplemap/keep_samplemap_linked.cpp>)
install(FILES interface/keep_samplemap_linked.cpp DESTINATION ${CMAKE_INSTALL_DATADIR}/samplemap)

# One export set per package component (core, output, samplemap), so that
# find_package(samplemap COMPONENTS core) loads core's targets and needs none of MRPT.
foreach(component core output samplemap)
  set(target samplemap_${component})
  if(component STREQUAL "samplemap")
    set(target samplemap_mrpt)
  endif()
  install(TARGETS ${target} EXPORT samplemap_${component}Targets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT samplemap_${component}Targets NAMESPACE samplemap::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/samplemap)
endforeach()
# Only the public API: include/ holds exactly the headers the umbrella headers samplemap.h,
# output.h and mrpt.h reach (InstalledPackage.HeadersArePublicAndSelfContained checks it); the
# library's own headers stay in src/.
install(DIRECTORY include/samplemap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/samplemap/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/samplemap)

# The library's internal headers (src/), for the in-tree app, tests, benchmarks and fuzz
# targets that test or reuse its internals; never installed or exported.
add_library(samplemap_internal_headers INTERFACE)
target_include_directories(samplemap_internal_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
