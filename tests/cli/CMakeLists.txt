# rawlog-reducer driven through its command line (cli_runner.h).
set_property(DIRECTORY PROPERTY LABELS cli)
samplemap_test_program(samplemap_cli_tests)
samplemap_runs_rawlog_reducer(samplemap_cli_tests)
