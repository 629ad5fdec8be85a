find_package(GTest REQUIRED)
include(GoogleTest)

# Real data is read in place, never copied: the shared datasets beside the checkout, or
# SAMPLEMAP_DATA_DIR from the environment at test time (see test_data.h).
get_filename_component(default_data_dir "${PROJECT_SOURCE_DIR}/../shared/datasets" ABSOLUTE)
set(SAMPLEMAP_TEST_DATA_DIR "${default_data_dir}" CACHE PATH "Folder holding carmen/*.log.gz")

file(GLOB test_sources CONFIGURE_DEPENDS *_test.cpp)
add_executable(samplemap_tests ${test_sources})
target_link_libraries(samplemap_tests PRIVATE samplemap::samplemap ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(samplemap_tests PRIVATE
  SAMPLEMAP_TEST_DATA_DIR="${SAMPLEMAP_TEST_DATA_DIR}"
  RAWLOG_REDUCER_EXE="$<TARGET_FILE:rawlog-reducer>"
  SAMPLEMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(samplemap_tests rawlog-reducer)
samplemap_warnings(samplemap_tests)
gtest_discover_tests(samplemap_tests DISCOVERY_TIMEOUT 60)

# find_package(samplemap) from an installed tree, as another project would use it.
add_test(NAME InstalledPackage.ConsumerBuildsAndRuns
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DINPUT=/usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz
                 -DEXPECTED=18506 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(InstalledPackage.ConsumerBuildsAndRuns PROPERTIES TIMEOUT 600)
