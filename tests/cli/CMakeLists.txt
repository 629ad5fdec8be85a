# rawlog-reducer driven through its command line (cli_runner.h).
set_property(DIRECTORY PROPERTY LABELS cli)
samplemap_test_program(samplemap_cli_tests)
samplemap_runs_rawlog_reducer(samplemap_cli_tests)
# PlannerSimple2D plans in the exported occupancy grid (gridmap_export_cli_test).
find_package(mrpt-nav REQUIRED)
target_link_libraries(samplemap_cli_tests PRIVATE mrpt::nav)
