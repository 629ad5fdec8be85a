// The app refuses a learning beyond the memory budget as a usage error of --memory-budget-mb,
// in one line, writing nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.h"
#include "test_data.h"

namespace {

using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;

const std::string kMalaga = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");

TEST(MemoryBudget, TheAppRefusesInOneLineNamingTheFlag) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const std::string out = (scratch_dir() / "budget.samplemap").string();
    const auto run =
        rawlog_reducer("reduce '" + kMalaga + "' -o '" + out + "' --memory-budget-mb 1 --quiet");
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_EQ(run.err.rfind("rawlog-reducer reduce: --memory-budget-mb: the cell grid of ", 0), 0u)
        << run.err;
    EXPECT_NE(run.err.find("more than the memory budget of 1 MiB; raise it"), std::string::npos)
        << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out));

    const auto zero =
        rawlog_reducer("reduce '" + kMalaga + "' -o '" + out + "' --memory-budget-mb 0 --quiet");
    EXPECT_EQ(zero.exit_code, 2);
    EXPECT_EQ(zero.err,
              "rawlog-reducer reduce: --memory-budget-mb: must lie from 1 to 1048576 (see "
              "rawlog-reducer reduce --help)\n");
}

}  // namespace
