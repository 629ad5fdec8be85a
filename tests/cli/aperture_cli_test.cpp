// --fix-aperture takes an aperture in degrees, above 0 and at most 360.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.h"
#include "test_data.h"

namespace {

using namespace samplemap::test;

TEST(Aperture, FixApertureFlagIsChecked) {
    const std::string path = mrpt_dataset("malaga-cs-fac-building.simplemap.gz");
    SAMPLEMAP_REQUIRE_FILE(path);
    for (const std::string bad : {"0", "361", "nan", "x"}) {
        const CliResult run =
            rawlog_reducer("info " + shell_quoted(path) + " --fix-aperture " + bad);
        EXPECT_EQ(run.exit_code, 2) << bad;
        EXPECT_NE(run.err.find("--fix-aperture"), std::string::npos) << run.err;
    }
}

}  // namespace
