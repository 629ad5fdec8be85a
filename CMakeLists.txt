cmake_minimum_required(VERSION 3.25)
project(samplemap VERSION 0.1.0 DESCRIPTION "Learning sample-based maps from aligned 2-D laser logs"
        LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SAMPLEMAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SAMPLEMAP_BUILD_BENCH "Build the benchmarks under bench/ (needs libbenchmark-dev)" OFF)
option(SAMPLEMAP_BUILD_FUZZ "Build the libFuzzer targets under fuzz/ (clang; see scripts/fuzz)" OFF)

include(GNUInstallDirs)
# Installed binaries find the project's own shared libraries without LD_LIBRARY_PATH.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)  # raw CARMEN logs are published as .clf.bz2
find_package(OpenMP REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-slam REQUIRED)  # CMetricMapBuilderICP aligns odometry logs
find_package(mrpt-graphslam REQUIRED)  # --align slam optimises its pose graph with MRPT's SPA
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# L-BFGS for fuzzy k-means' quasi-Newton acceleration (FuzzyAcceleration::QuasiNewton).
pkg_check_modules(LBFGS REQUIRED IMPORTED_TARGET liblbfgs)

# Warnings apply to the project's own targets only, not to the dependencies' headers.
function(samplemap_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

add_subdirectory(libs/samplemap)
add_subdirectory(apps/rawlog-reducer)

if(SAMPLEMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SAMPLEMAP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SAMPLEMAP_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/samplemapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/samplemapConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/samplemap)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/samplemapConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/samplemapConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/samplemapConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/samplemap)
# Example .ini files for MRPT's apps (pf-localization, CMultiMetricMap users).
install(DIRECTORY share/samplemap DESTINATION ${CMAKE_INSTALL_DATADIR})
