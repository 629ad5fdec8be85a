find_package(GTest REQUIRED)
find_package(EXPAT REQUIRED)  # reads back the SVG figures
find_package(nlohmann_json 3 REQUIRED)  # reads the app's JSON reports, never searched as text
find_package(octomap REQUIRED)  # builds the trees the memory report is checked against
find_package(mrpt-slam REQUIRED)  # MRPT's ICP, aligning scans to CSampleBasedMap
include(GoogleTest)

# Real data is read in place, never copied: the shared datasets beside the checkout, or
# SAMPLEMAP_DATA_DIR from the environment at test time (see test_data.h).
get_filename_component(default_data_dir "${PROJECT_SOURCE_DIR}/../shared/datasets" ABSOLUTE)
set(SAMPLEMAP_TEST_DATA_DIR "${default_data_dir}" CACHE PATH "Folder holding carmen/*.log.gz")

# A test file goes by what it runs: unit/ the libraries in the test's own process, cli/
# rawlog-reducer through cli_runner.h, mrpt_apps/ MRPT's stock apps or an installed package.
file(GLOB misplaced_tests CONFIGURE_DEPENDS *_test.cpp)
if(misplaced_tests)
  message(FATAL_ERROR "${misplaced_tests}: a test file belongs in tests/unit, tests/cli or "
                      "tests/mrpt_apps (see tests/CMakeLists.txt)")
endif()

# One program per kind, in build/tests, built from its folder's *_test.cpp; every test in a
# folder carries the folder's label (its directory's LABELS), so `ctest -L unit` runs one kind.
function(samplemap_test_program program)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(${program} ${sources})
  set_target_properties(${program} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # With the library's internal headers (the tests check its internals one by one) and the
  # experiment module (its stage runs are compared with learn(): experiment_stages_test).
  target_link_libraries(${program} PRIVATE rawlog_reducer_experiment samplemap::samplemap
    samplemap::output samplemap_internal_headers ZLIB::ZLIB BZip2::BZip2 PkgConfig::CAIRO EXPAT::EXPAT
    GTest::gtest_main nlohmann_json::nlohmann_json ${OCTOMAP_LIBRARIES} mrpt::slam)
  target_include_directories(${program} SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # shared headers
  target_compile_definitions(${program} PRIVATE
    SAMPLEMAP_TEST_DATA_DIR="${SAMPLEMAP_TEST_DATA_DIR}"
    SAMPLEMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  samplemap_warnings(${program})
  gtest_discover_tests(${program} DISCOVERY_TIMEOUT 60)
endfunction()

# Only the programs that run rawlog-reducer know where it is (cli_runner.h needs it).
function(samplemap_runs_rawlog_reducer program)
  target_compile_definitions(${program} PRIVATE
    RAWLOG_REDUCER_EXE="$<TARGET_FILE:rawlog-reducer>")
  add_dependencies(${program} rawlog-reducer)
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(mrpt_apps)
add_custom_target(samplemap_tests)  # all three programs
add_dependencies(samplemap_tests samplemap_unit_tests samplemap_cli_tests samplemap_mrpt_app_tests)
