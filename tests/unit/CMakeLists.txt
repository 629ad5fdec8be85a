# The libraries, called in the test's own process: no app runs.
set_property(DIRECTORY PROPERTY LABELS unit)
samplemap_test_program(samplemap_unit_tests)

