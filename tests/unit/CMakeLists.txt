# The libraries, called in the test's own process: no app runs.
set_property(DIRECTORY PROPERTY LABELS unit)
samplemap_test_program(samplemap_unit_tests)

# A test meets missing data as a failure unless SAMPLEMAP_ALLOW_MISSING_DATA=1 makes it skip:
# ModelSize's first test, with SAMPLEMAP_DATA_DIR an empty folder.
set(no_data ${CMAKE_CURRENT_BINARY_DIR}/no_data)
file(MAKE_DIRECTORY ${no_data})
add_test(NAME MissingData.TestFailsUnlessAllowedToSkip
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_missing_data.sh
                 "data not found: ${no_data}/carmen/" --
                 env SAMPLEMAP_DATA_DIR=${no_data} $<TARGET_FILE:samplemap_unit_tests>
                 --gtest_filter=ModelSize.CurveMatchesErrorFromScratchOnRealData)
